name: modes_high_002
grid: |
  XXXXDOXX
  XXX    P
  XX X2  X
  XX1 X  X
  XXX    X
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 50.00%'
