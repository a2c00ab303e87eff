name: pa_val_b_001
grid: |
  XXXXXXXX
  XX XX XX
  X   P2XX
  S XX   X
  X X  XDX
  X 1    O
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 26.32%'
