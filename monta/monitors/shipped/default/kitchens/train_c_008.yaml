name: train_c_008
grid: |
  XXXXSXPXXX
  XX     XXX
  XX1XXX  OX
  X  2  D XX
  XXX X  XXX
  XXXXX XXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 27.78%'
