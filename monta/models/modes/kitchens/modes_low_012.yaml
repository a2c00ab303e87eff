name: modes_low_012
grid: |
  XXXXXXXXX
  XXX  2  X
  XXXSP X X
  XXO  1 PX
  XXXXX DXX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 33.33%'
