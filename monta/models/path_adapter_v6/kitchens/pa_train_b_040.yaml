name: pa_train_b_040
grid: |
  XXXPXXX
  XO   2X
  X  X  X
  XXS1  P
  XXXXXDX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 45.45%'
