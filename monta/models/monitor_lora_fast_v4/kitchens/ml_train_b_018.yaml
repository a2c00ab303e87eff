name: ml_train_b_018
grid: |
  XXXXXXXX
  X12  XXX
  X X  XXX
  X  OS XX
  X      P
  XXXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 37.50%'
