name: ml_val_b_005
grid: |
  XXXXXXXX
  XXPSXXXX
  X 2  DXX
  XX1  OXX
  XXX XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 37.50%'
