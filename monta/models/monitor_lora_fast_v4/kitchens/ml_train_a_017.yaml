name: ml_train_a_017
grid: |
  XOPXXXXXX
  X   XXXXX
  X X  XXXX
  XX  X XXX
  D1      X
  XX2XP XXX
  XXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 33.33%'
