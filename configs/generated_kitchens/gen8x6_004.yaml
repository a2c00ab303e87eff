name: gen8x6_004
grid: |
  XDXXXXXX
  X 2    X
  X  S XPX
  X X OXXX
  X1  XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 21.43%'
