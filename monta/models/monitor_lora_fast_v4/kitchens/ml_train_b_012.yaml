name: ml_train_b_012
grid: |
  XOSXXXXX
  X  XXXXX
  P   1XXX
  XX   XXX
  XXX   2X
  XXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 46.15%'
