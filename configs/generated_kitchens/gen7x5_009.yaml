name: gen7x5_009
grid: |
  XSXXXPX
  X  XX X
  X1 X 2X
  XX   OX
  XXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 20.00%'
