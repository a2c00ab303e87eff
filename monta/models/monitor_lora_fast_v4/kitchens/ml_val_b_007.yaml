name: ml_val_b_007
grid: |
  XXXXSXXX
  O X 1  X
  X    X X
  XX PXDXX
  X     2X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 29.41%'
