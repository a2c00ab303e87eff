name: ml_train_c_009
grid: |
  XXXOXXXXXX
  X X   XXXX
  D S X1XXXX
  X X  XXXXX
  X X X XXXX
  X2     XXX
  XXPXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 26.32%'
