name: pa_train_b_032
grid: |
  XXXXXXX
  X  SXXX
  XX DXXX
  X1   XX
  X2P OXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 44.44%'
