name: gen6x6_004
grid: |
  XXXDXX
  XP  XX
  X2 XXX
  XS  XX
  XXO 1X
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 25.00%'
