name: modes_high_004
grid: |
  XSXXXXXX
  X 2  XXX
  X     OX
  X D 1PXX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 66.67%'
