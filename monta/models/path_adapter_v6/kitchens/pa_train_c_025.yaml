name: pa_train_c_025
grid: |
  XOXXXXXX
  X 2X   S
  X    XXX
  XX XX DX
  X    1XX
  X X X  X
  XXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 20.00%'
