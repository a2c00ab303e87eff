name: gen7x5_010
grid: |
  XXOXXXX
  X   DXX
  X X2XXX
  X   1PX
  XXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 44.44%'
