name: pa_train_a_005
grid: |
  XXXXXX
  XXXXXX
  XD X X
  XX1X X
  X2   P
  XXOSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 25.00%'
