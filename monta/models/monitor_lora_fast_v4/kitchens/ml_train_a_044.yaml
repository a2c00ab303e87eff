name: ml_train_a_044
grid: |
  XXXXXXXXX
  XPX  X  X
  S 1 X2 XX
  XOX   XXX
  XXXX XXXX
  XXX  XXXX
  XXXXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 20.00%'
