name: train_b_008
grid: |
  XSXXXXPX
  X   XX X
  X O 1  X
  XDX XX2X
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 18.18%'
