name: gen9x5_003
grid: |
  XXXXXXXXX
  X2 X  PXX
  X1   XXXX
  XO S   XX
  XXXXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 33.33%'
