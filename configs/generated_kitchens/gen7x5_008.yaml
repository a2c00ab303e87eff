name: gen7x5_008
grid: |
  XXXXXXX
  XP    X
  X  1S D
  XPXX2 X
  XXXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 40.00%'
