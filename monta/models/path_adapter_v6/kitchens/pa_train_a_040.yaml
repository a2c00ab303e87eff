name: pa_train_a_040
grid: |
  XXXPXX
  XXX  X
  XD  1X
  XX2  X
  XO XSX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 44.44%'
