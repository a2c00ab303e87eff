name: gen9x5_011
grid: |
  XXXXXXXOX
  XXXX X1 D
  XX      P
  XX X X2 X
  XXSXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 38.46%'
