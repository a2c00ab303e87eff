name: ml_train_c_036
grid: |
  XXXXXXPXXX
  XXX    XXX
  XO XX XX2X
  X  X     X
  XX 1 X X X
  XXX XX SXX
  XXXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 23.81%'
