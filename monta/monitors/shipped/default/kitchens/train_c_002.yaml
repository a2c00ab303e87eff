name: train_c_002
grid: |
  XXXXXXXXXX
  XXXXXX 1XX
  XXXXXXX SX
  X XX X   X
  X        X
  X XX X P2X
  XXXXDXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 40.00%'
