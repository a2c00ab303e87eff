name: gen7x5_012
grid: |
  XXXXXXX
  XXXXXXX
  P 2 DXX
  XS 1OXX
  XXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 40.00%'
