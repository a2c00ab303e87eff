name: val_a_002
grid: |
  XXXXDXXXX
  XXXS   1X
  XXP   X X
  XXP X X X
  XXX2OXXXX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50001, 9x7): fluency 16.67%'
