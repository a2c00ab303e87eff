name: gen8x6_006
grid: |
  XXXXSPXX
  X     XX
  P XXXXXX
  X OX1XXX
  D   2 XX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 23.08%'
