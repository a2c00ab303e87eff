name: ml_train_b_017
grid: |
  XPXXXDXX
  X  2  SX
  X X1XXXX
  O XPXXXX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 12.50%'
