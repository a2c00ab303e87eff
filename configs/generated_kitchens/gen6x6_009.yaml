name: gen6x6_009
grid: |
  XPXXSX
  X 2  D
  XX  XX
  XX1OXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 28.57%'
