name: modes_high_003
grid: |
  XPXXXXXX
  X  1   X
  X XXX XX
  X      X
  D  X2X X
  XSOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 61.11%'
