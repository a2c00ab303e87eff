name: ml_train_c_029
grid: |
  XXDSXXXXXX
  X     XXXX
  X X X PXXX
  O2X  XXXXX
  X X XXXXXX
  X X  1XXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 17.65%'
