name: pa_train_d_033
grid: |
  XXXXXXXXX
  XXXXO  SX
  XXX   X P
  XX XX 1 X
  D     X2X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
