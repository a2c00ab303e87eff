name: ml_train_a_033
grid: |
  XXXXXOXXX
  X 2     S
  XXXXX  XX
  XXXX X  X
  XXXP X XX
  XXD    1X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 26.32%'
