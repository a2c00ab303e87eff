name: pa_train_d_040
grid: |
  XXXXXOXXX
  X  21   X
  XXXD    X
  XXXXXXPSX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 45.45%'
