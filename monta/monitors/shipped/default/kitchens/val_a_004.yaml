name: val_a_004
grid: |
  XXXPXXXXX
  X   XXXXX
  XD   XXXX
  X   2 XXX
  XXO1XXXXX
  XXXSXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50001, 9x7): fluency 50.00%'
