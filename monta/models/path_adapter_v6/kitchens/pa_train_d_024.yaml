name: pa_train_d_024
grid: |
  XXXXSXXXX
  X XX X  X
  P    X1 D
  X X     X
  O  XX2X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 40.00%'
