name: pa_val_b_002
grid: |
  XXXXXXXX
  XXXXXXXX
  XOXX2 XX
  X XX X1X
  X X  D P
  X      X
  XXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 20.00%'
