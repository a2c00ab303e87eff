name: ml_train_c_044
grid: |
  XXXXXXXXXX
  XXXXXX   D
  XXXXXO   X
  XPXX2 X  X
  X    X  XX
  XXS 1  XXX
  XXXXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 45.00%'
