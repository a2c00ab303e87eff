name: pa_val_b_008
grid: |
  XXXXXXXX
  X XXXSXX
  X X   XX
  X  XX  X
  X1X2 X X
  O      X
  XXXDXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 26.32%'
