name: ml_train_c_048
grid: |
  XXXXXXXXXX
  X  X 2  XX
  P   XS1  X
  XXX     DX
  X   X X  X
  XXXX   X O
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 33.33%'
