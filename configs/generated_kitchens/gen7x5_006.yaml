name: gen7x5_006
grid: |
  XOXDXXX
  X    XX
  XX XPXX
  X21 XXX
  XXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 12.50%'
