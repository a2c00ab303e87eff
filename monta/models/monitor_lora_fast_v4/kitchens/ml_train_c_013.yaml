name: ml_train_c_013
grid: |
  XXDXXXXXXX
  X        S
  XX1X X X X
  O   XXXX2X
  XX XXXX  X
  X   XXXX X
  XXPXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 34.78%'
