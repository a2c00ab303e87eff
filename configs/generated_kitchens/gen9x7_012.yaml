name: gen9x7_012
grid: |
  XXXXXXXXX
  X   1 XXX
  X XXXXXXX
  X      SX
  XX2O X PX
  XXXD  XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 17.65%'
