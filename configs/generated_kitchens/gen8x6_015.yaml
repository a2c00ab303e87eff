name: gen8x6_015
grid: |
  XXDXXXXX
  XX  X OX
  X X  1XX
  X    XXX
  X 2XSXXX
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 15.38%'
