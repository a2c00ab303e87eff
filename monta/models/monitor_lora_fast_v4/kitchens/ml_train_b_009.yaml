name: ml_train_b_009
grid: |
  XXXXPXOX
  XPXX X X
  X XX   X
  X2X  XXX
  X    1 D
  XXXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 20.00%'
