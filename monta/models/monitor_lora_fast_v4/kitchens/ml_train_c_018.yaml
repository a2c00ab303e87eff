name: ml_train_c_018
grid: |
  XXXXXXXXXX
  XXXXXX   D
  XXXXXX   X
  XXXXO1   X
  XXXX XX XX
  XXXX    2S
  XXXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 47.06%'
