name: gen6x6_015
grid: |
  XPXXXX
  X2O1XX
  D   XX
  XX SXX
  XX XXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 28.57%'
