name: gen9x7_011
grid: |
  XXXXXXXXX
  O 1 XXXXX
  XX DXXXXX
  X   SXXXX
  X    XXXX
  P X2XXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 46.15%'
