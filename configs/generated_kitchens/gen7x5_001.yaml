name: gen7x5_001
grid: |
  XXXXXXX
  XXX PXX
  XX  DXX
  O2 1XXX
  XXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 33.33%'
