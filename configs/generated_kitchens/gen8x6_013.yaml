name: gen8x6_013
grid: |
  XXXXXXXX
  P2  XXXX
  X SXXXXX
  O    XXX
  XXXP1DXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 11.11%'
