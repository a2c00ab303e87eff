name: gen7x5_013
grid: |
  XXXXXXX
  XXDX XX
  XX    S
  XXX12 O
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 25.00%'
