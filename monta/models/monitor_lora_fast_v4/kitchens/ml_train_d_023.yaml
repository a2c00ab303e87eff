name: ml_train_d_023
grid: |
  XXSXXDX
  X     X
  X  1X X
  O  X XX
  X   2XX
  XXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
