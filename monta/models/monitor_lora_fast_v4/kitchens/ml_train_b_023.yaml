name: ml_train_b_023
grid: |
  XXXXXXXX
  X    X S
  D XX   X
  XO   X X
  X 1X2  X
  XXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 27.78%'
