name: gen9x5_013
grid: |
  XXXXSXXOX
  XX      X
  XXXX X 1X
  XXX  2X D
  XXXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 30.77%'
