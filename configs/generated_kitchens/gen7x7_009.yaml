name: gen7x7_009
grid: |
  XPXXXXX
  X2 O XX
  XS   XX
  X  1  X
  XXXX DX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 50.00%'
