name: gen8x6_008
grid: |
  XXPXXXXX
  X  XXXXX
  D  SXXXX
  O1  2XXX
  XX XXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 44.44%'
