name: gen8x6_012
grid: |
  XXSXXXXX
  XX2PXXXX
  X   XXXX
  X1 XXXXX
  X   OXXX
  XDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 44.44%'
