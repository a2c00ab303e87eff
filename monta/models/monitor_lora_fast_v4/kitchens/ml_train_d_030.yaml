name: ml_train_d_030
grid: |
  XXXOXXX
  XX  2XX
  XXSX 1X
  XXXX XX
  XXX   D
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
