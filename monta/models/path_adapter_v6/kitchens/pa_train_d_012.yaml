name: pa_train_d_012
grid: |
  XXXXXOXXX
  X  X 1XXX
  X    X  X
  P S X 2 X
  D     X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 42.86%'
