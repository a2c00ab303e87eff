name: pa_train_b_050
grid: |
  XXXPXOX
  X 1   X
  XDX2  X
  XXXXPSX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 37.50%'
