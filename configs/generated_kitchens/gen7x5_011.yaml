name: gen7x5_011
grid: |
  XXXXXXX
  X XXD X
  P2 X  S
  O  1  X
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 45.45%'
