name: pa_train_a_010
grid: |
  XXDXOX
  S   1X
  X X  X
  XX  2X
  XP XXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 36.36%'
