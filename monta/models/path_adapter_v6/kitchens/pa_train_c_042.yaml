name: pa_train_c_042
grid: |
  XXXPXXXX
  X   D  X
  X      X
  X X XX X
  XX1X2  S
  X    X X
  XOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 39.13%'
