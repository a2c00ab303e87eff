name: gen6x6_001
grid: |
  XXXXXX
  X  1 P
  S X 2X
  D X XX
  XOXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 22.22%'
