name: modes_high_008
grid: |
  XXXXXXXX
  XX 1 PXX
  X X  XXX
  X   2  D
  XXO    X
  XXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 56.25%'
