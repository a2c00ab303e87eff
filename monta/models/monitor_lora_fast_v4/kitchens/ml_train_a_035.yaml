name: ml_train_a_035
grid: |
  XXXXXXXXX
  XX XXXXXX
  X   XXXXX
  S  2  1XX
  XO XPXXXX
  X     DXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 31.25%'
