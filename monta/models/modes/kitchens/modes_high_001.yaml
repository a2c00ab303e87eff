name: modes_high_001
grid: |
  XXXXXXXX
  X1   SXX
  X2X OXXX
  X   PXXX
  X DXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 60.00%'
