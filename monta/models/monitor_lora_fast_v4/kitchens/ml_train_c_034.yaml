name: ml_train_c_034
grid: |
  XXDXXXXXXX
  X   XSXXXX
  X X X OXXX
  X  X   PXX
  X   X X XX
  X P  1 2 X
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 30.43%'
