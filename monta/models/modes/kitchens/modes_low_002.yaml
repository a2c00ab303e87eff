name: modes_low_002
grid: |
  XXXXXXXXX
  XXX   XXX
  XX  PXXXX
  X  X XXXX
  XX 1 XXXX
  P  S  2XX
  XODXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 25.00%'
