name: pa_train_b_037
grid: |
  XXXXXXX
  XXXPXXX
  XS  XXX
  XXX12XX
  XX   XX
  XXXODXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 28.57%'
