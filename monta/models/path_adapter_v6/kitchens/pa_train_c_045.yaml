name: pa_train_c_045
grid: |
  XXXXXXXX
  XXXXXX X
  XXP1 X X
  XXXX   X
  XXX 2D S
  XXXX   X
  XXXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 38.46%'
