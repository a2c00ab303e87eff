name: modes_mid_003
grid: |
  XXXDPSXXX
  X     XXX
  O12 XXXXX
  XX   XXXX
  XX X  XXX
  XX X XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 43.75%'
