name: train_d_004
grid: |
  XXXXXXX
  XXXXXXX
  XX XXPX
  XX 1X X
  S   2 X
  XXDXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 22.22%'
