name: gen9x5_014
grid: |
  XXXXXXXXX
  XDX   XXX
  X  O 2XXX
  XX  1  XX
  XXXXXSPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 33.33%'
