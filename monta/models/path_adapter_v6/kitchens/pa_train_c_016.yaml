name: pa_train_c_016
grid: |
  XXXPXDXX
  XXX    X
  XXSXXX1X
  XX   X X
  XXXX   X
  XXXX2P X
  XXXXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 14.29%'
