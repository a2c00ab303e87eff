name: gen7x7_011
grid: |
  XXXXXXX
  XXDS XX
  X2    O
  XXX X X
  XX   XX
  X1 X  X
  XXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 26.67%'
