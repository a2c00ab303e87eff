name: gen6x6_003
grid: |
  XDXXXX
  X X2PX
  S    P
  X O  X
  XXX1XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 50.00%'
