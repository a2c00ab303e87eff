name: ceiling_high_002
grid: |
  XXXSXXXX
  XX  XXXX
  X   PXXX
  D 1 XXXX
  X 2 OXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2812, 8x6): fluency 63.64%'
