name: ceiling_high_001
grid: |
  XXXXXXSX
  D  X X O
  X   2  X
  X 1XX  X
  X    XXX
  XXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2812, 8x6): fluency 50.00%'
