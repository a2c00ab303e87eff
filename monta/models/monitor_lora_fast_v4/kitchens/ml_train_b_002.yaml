name: ml_train_b_002
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXP X O
  XXXX 2 D
  XXX  X1X
  XXXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 12.50%'
