name: modes_low_007
grid: |
  XXXXXXPXX
  X       X
  X X X1XXX
  XX   XXXX
  S  2XXXXX
  XXO  XXXX
  XXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 33.33%'
