name: pa_train_c_035
grid: |
  XSPXXXOX
  X  X   X
  X   X XX
  X XX 2 X
  X    X D
  X1X X  X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 22.73%'
