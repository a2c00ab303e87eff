name: gen8x6_005
grid: |
  XXXXXXXX
  X 2    X
  XO X S X
  X X   PX
  X   X 1D
  XXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 22.22%'
