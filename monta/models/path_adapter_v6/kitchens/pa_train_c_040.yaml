name: pa_train_c_040
grid: |
  XXXXXXXX
  XXXXX  X
  XX2XXX X
  XX X1  P
  D     XX
  XXSOXPXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 30.77%'
