name: pa_train_b_028
grid: |
  XXXXXXX
  XXXXDXX
  XPX  XX
  S 1 2XX
  O XXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 28.57%'
