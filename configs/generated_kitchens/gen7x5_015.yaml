name: gen7x5_015
grid: |
  XSOXPXX
  X     X
  X X XDX
  X 12 XX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 45.45%'
