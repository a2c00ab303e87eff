name: ml_train_b_041
grid: |
  XXXXDXXX
  P X   XX
  O  1X XX
  S X XXXX
  X  2XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 46.15%'
