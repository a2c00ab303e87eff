name: train_c_003
grid: |
  XDXXXXXXXX
  X  X  XXXX
  XX   X   X
  XPX X 2XXX
  X   1 XX X
  X X X    O
  XSXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 16.00%'
