name: gen8x6_001
grid: |
  XXSXXXXX
  XX 1  OX
  X2  XXXX
  XX DXXXX
  XX  PXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 20.00%'
