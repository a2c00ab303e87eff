name: ml_train_b_027
grid: |
  XXXXXXXX
  XXDXXXXX
  XX XXXXX
  XX XX SX
  X  1  2X
  XPOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 22.22%'
