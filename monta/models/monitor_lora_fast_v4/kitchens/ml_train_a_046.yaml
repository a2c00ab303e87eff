name: ml_train_a_046
grid: |
  XXXXXXSPX
  X   X   X
  XX1X X  X
  XD      X
  X  2XO XX
  X X  XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 43.48%'
