name: gen6x6_012
grid: |
  XXXXSX
  XX  2X
  XXX 1X
  XXD PX
  XX   X
  XXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 44.44%'
