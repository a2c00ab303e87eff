name: gen7x7_006
grid: |
  XXXPXOX
  X X 1 D
  X   2XX
  XXX SXX
  XXXPXXX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 44.44%'
