name: ml_train_b_050
grid: |
  XXXXXPOX
  XXXXX  X
  XXXX1 2D
  XXXXXX X
  XXXX   X
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 22.22%'
