name: gen9x5_015
grid: |
  XXXDXXXXX
  XX  XXXXX
  XS X2XXXX
  XO  1 PXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 12.50%'
