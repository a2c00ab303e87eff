name: gen6x6_002
grid: |
  XXXXXX
  XS O P
  XX  2X
  XXX XX
  X  1XX
  XDPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 11.11%'
