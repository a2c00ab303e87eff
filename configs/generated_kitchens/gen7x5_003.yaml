name: gen7x5_003
grid: |
  XXXXXPX
  X 1   X
  X  D  S
  X   X2O
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 46.15%'
