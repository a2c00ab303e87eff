name: gen9x7_007
grid: |
  XXXXXXXOX
  XX      X
  XXX  2XXX
  X1  X X X
  XDX   X X
  P   X   X
  XSXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 37.50%'
