name: gen7x5_004
grid: |
  XPXSXXX
  O1  XXX
  D  2XXX
  XPXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 50.00%'
