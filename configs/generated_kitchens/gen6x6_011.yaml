name: gen6x6_011
grid: |
  XXXDSX
  X    O
  P12P X
  X XXXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 50.00%'
