name: pa_train_d_010
grid: |
  XXXXXXXXX
  X  1XXXXX
  XX SX O D
  X   X2  X
  X X   X P
  XXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 23.53%'
