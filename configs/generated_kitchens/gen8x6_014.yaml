name: gen8x6_014
grid: |
  XOXXPXXX
  P2   XXX
  S X1XXXX
  X XXXXXX
  X XXXXXX
  XDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 25.00%'
