name: modes_low_008
grid: |
  XXXXXXOXX
  XXX XX XX
  X  1    X
  XXX X2SPX
  XXXX  D X
  XXXXX   X
  XXXXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 35.29%'
