name: pa_val_b_003
grid: |
  XXXXXXXX
  XXXXXSXX
  XXO X  P
  XX  XX1D
  XXP X  X
  XX2   XX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 23.08%'
