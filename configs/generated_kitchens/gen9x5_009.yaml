name: gen9x5_009
grid: |
  XXXXXXXXX
  XX XD XXX
  O    2SXX
  X X1X PXX
  XXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 40.00%'
