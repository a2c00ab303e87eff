name: modes_high_005
grid: |
  XXXXXPXX
  O     XX
  XXS    X
  XX  X  X
  XXX2D1 X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 56.25%'
