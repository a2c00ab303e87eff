name: pa_train_d_004
grid: |
  XXXXXXXXX
  XP X    X
  X    X OX
  X  X  X X
  X X1 2  X
  XSXXXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 38.10%'
