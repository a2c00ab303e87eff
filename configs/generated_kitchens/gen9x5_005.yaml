name: gen9x5_005
grid: |
  XXXXXPXOX
  XX1XX   X
  X    2D X
  XX X XXXX
  XXXXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 33.33%'
