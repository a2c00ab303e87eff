name: ml_train_b_044
grid: |
  XXXXXSXX
  XOXXX DX
  X XX2 1X
  X      P
  X  X   X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 50.00%'
