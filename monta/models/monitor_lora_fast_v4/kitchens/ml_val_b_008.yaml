name: ml_val_b_008
grid: |
  XXXXXXXX
  XO X  XX
  X   X2XX
  X  X  XX
  XX 1   P
  XXXXDSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 37.50%'
