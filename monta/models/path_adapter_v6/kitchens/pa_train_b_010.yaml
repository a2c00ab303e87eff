name: pa_train_b_010
grid: |
  XXXXXXX
  XXPOX2X
  XX 1X D
  XXX   X
  XXX S X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 33.33%'
