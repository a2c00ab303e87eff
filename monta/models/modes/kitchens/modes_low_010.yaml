name: modes_low_010
grid: |
  XXXXXXXXX
  X  P 1 XX
  X XO XXXX
  X 2    XX
  X S PXXXX
  X     DXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 40.00%'
