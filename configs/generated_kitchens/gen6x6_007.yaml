name: gen6x6_007
grid: |
  XXXXDX
  XX1  X
  XXO  X
  XX X X
  XS2  P
  XXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 30.00%'
