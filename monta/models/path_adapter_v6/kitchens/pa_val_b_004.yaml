name: pa_val_b_004
grid: |
  XXSXXXXX
  XX  X  X
  XX  2  D
  X   XO X
  XX X P X
  X   1X X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 42.86%'
