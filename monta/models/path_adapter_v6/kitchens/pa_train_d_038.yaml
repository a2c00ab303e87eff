name: pa_train_d_038
grid: |
  XXXXDXXXX
  X X   XXX
  O  X S XX
  X     2 X
  XXX X X1X
  XXXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 44.44%'
