name: pa_train_b_002
grid: |
  XXXXDXX
  P    1X
  XOS X2X
  XXXXXXX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 28.57%'
