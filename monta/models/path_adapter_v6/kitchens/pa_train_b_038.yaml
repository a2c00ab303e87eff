name: pa_train_b_038
grid: |
  XXDXPXX
  X2   XX
  S  1XXX
  XXXOXXX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 28.57%'
