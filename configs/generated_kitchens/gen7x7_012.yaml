name: gen7x7_012
grid: |
  XXXXXXX
  XXXXXXX
  XOXXXXX
  X  SXXX
  X X 1XX
  X   2 D
  XXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 30.00%'
