name: gen6x6_006
grid: |
  XXXXXX
  XSXXXX
  D  XXX
  X2O XX
  X   1X
  XXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 37.50%'
