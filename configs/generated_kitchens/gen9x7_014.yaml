name: gen9x7_014
grid: |
  XXXXSXDXX
  XXXX X  X
  XXXX X XX
  XXX  X XX
  XXXX 1 2X
  XXXXX O P
  XXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 28.57%'
