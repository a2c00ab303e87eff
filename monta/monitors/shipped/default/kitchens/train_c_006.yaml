name: train_c_006
grid: |
  XXSXXXXXXX
  O1   XXXXX
  XX X XXXXX
  XXX2 XX XX
  XX X X  PX
  XX      XX
  XXXXXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 31.58%'
