name: modes_mid_001
grid: |
  XXXXXXXXX
  XXXXX  XX
  XXXSXX  X
  XXD    XX
  XXXX P  X
  XXXXX 12X
  XXXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 42.86%'
