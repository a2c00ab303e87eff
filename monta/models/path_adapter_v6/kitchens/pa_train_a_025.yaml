name: pa_train_a_025
grid: |
  XXXXXX
  XX1  X
  XX X O
  XP 2 S
  XXX XX
  XXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 44.44%'
