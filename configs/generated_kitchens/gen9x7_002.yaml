name: gen9x7_002
grid: |
  XXXXXXXXX
  XX X XXXX
  X 1  XXXX
  O  X XXXX
  D XXXXXXX
  X 2 XXXXX
  XSXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 38.46%'
