name: ml_train_a_013
grid: |
  XXXXXSXXX
  XXXX    X
  XXXX    X
  XXXXX X X
  XX 1   XX
  XXX  X 2D
  XXXXPXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 42.11%'
