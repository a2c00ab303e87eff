name: ml_train_d_035
grid: |
  XXOXXXX
  XX  PXX
  XX 2XXX
  XX 1DXX
  XS XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 28.57%'
