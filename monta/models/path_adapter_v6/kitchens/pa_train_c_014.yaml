name: pa_train_c_014
grid: |
  XXXXOXXX
  XXS  X X
  XXXX   X
  XXP  1 X
  XXXX2X X
  XXXXD  X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 35.71%'
