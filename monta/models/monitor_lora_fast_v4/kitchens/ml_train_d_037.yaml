name: ml_train_d_037
grid: |
  XXXXXXX
  XXX XXX
  XX  X X
  S  2  X
  XX1D PX
  XXPXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 36.36%'
