name: ceiling_low_001
grid: |
  XXPXXXXXX
  XO XXXXXX
  XX  XXXXX
  S  2XXXXX
  X X 1 XXX
  XX  XXXXX
  XXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 33.33%'
