name: ml_train_b_006
grid: |
  XXXXXXXX
  XXXXXPXX
  XXXX   X
  XXXD1X X
  XXXO 2 S
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 50.00%'
