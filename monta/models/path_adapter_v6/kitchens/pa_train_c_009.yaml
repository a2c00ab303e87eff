name: pa_train_c_009
grid: |
  XXXXXXXX
  XXXXXXSX
  XX XXX X
  XD     X
  XXXX X2X
  XXX   1X
  XXXPOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 46.15%'
