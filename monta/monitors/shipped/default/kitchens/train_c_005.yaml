name: train_c_005
grid: |
  XXSXXPXXXX
  X   X XXXX
  XX     XXX
  XXX OX 1XX
  XX  2 X PX
  XXX  DXXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 47.37%'
