name: ml_train_a_036
grid: |
  XXXXDXXXX
  X X     X
  O    XX X
  X X X1  X
  X  X S XX
  X P  2  X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 38.46%'
