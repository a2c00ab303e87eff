name: ml_train_d_029
grid: |
  XXXOXXX
  XX  XPX
  XXS  2X
  XX  1 X
  XD X XX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 36.36%'
