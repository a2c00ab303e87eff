name: gen7x5_005
grid: |
  XXXXXXX
  XS DXXX
  XX1XXXX
  X2  OXX
  XXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 20.00%'
