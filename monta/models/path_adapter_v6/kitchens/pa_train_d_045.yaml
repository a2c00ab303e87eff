name: pa_train_d_045
grid: |
  XXXODXXXX
  X X   X X
  X  XX   X
  X1X X   X
  X   2 XXX
  XSPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 35.00%'
