name: train_a_005
grid: |
  XXDPXXXXX
  XX  XXXXX
  XPO XXXXX
  X 1  2XXX
  XXX  X  X
  XXXX    X
  XXXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 31.25%'
