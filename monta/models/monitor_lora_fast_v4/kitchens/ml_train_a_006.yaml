name: ml_train_a_006
grid: |
  XXXXXPXXX
  XXDXX   X
  XX    XSX
  XXXX   XX
  XXXOX1X X
  XXX   2 X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 17.65%'
