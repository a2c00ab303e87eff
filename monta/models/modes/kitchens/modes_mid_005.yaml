name: modes_mid_005
grid: |
  XXXXXPXXX
  XX      X
  XX    X2O
  XXXX1X  X
  XXXX  SDX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 50.00%'
