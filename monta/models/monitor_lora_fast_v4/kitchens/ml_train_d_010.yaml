name: ml_train_d_010
grid: |
  XXSXXXX
  XD 2XXX
  P  XXXX
  XX1 OXX
  XXX XXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 28.57%'
