name: ml_train_a_018
grid: |
  XXXXXXXXX
  S  XXXXXX
  XX1  DXXX
  XXX  2XXX
  XXXX   PX
  XXXXXO XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 41.67%'
