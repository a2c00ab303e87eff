name: gen6x6_010
grid: |
  XXXXXX
  XXD  X
  XXOX X
  XX   X
  X 12 S
  XXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 30.00%'
