name: gen7x5_007
grid: |
  XXXSXOX
  XXD  1P
  XXXX XX
  XXX2  X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 28.57%'
