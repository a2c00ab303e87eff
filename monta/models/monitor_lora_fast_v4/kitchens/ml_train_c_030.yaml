name: ml_train_c_030
grid: |
  XXXXXXXXXX
  X X XXXXXX
  P   1 XXXX
  XXX XXXXXX
  X     X OX
  X X  2   D
  XSXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 38.10%'
