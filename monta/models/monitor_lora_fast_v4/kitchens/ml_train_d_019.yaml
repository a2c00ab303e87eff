name: ml_train_d_019
grid: |
  XXXPXXX
  X X  XX
  X 2 1OX
  XXX X X
  X     X
  XXSDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 35.71%'
