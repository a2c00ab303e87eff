name: pa_train_c_031
grid: |
  XXSXOXXX
  X    2XX
  D   X XX
  XPXX1 XX
  XXXXX XX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 41.67%'
