name: ml_train_d_008
grid: |
  XXXPXXX
  XX 2XXX
  XXX   X
  XXX S X
  XXXO1 D
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 33.33%'
