name: ml_train_c_022
grid: |
  XXXXXXXXDX
  XXXX2 XX X
  XXXXX    X
  XXXXXO X X
  XXXXX S  P
  X  1    XX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 21.05%'
