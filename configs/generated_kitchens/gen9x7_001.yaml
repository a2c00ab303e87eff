name: gen9x7_001
grid: |
  XXXXXXXXX
  XXX OXXXX
  XXX2XXXXX
  XX  XXXXX
  X    XXXX
  X 1X   XX
  XSXXDXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 23.08%'
