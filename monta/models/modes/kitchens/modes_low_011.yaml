name: modes_low_011
grid: |
  XXXXXXXXX
  XX1  X DX
  XXXX2   X
  XXP   XXX
  XXXX X  X
  XX     XX
  XXXSOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 31.58%'
