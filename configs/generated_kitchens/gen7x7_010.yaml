name: gen7x7_010
grid: |
  XXXOXXX
  XXX XXX
  XXX PXX
  P X XXX
  D   1XX
  X2S XXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 40.00%'
