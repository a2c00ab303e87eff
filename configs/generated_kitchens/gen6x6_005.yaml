name: gen6x6_005
grid: |
  XXXXXX
  XPXXXX
  X ODXX
  S2  XX
  XXX1 X
  XXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 33.33%'
