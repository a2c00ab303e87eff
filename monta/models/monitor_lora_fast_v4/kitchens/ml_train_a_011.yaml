name: ml_train_a_011
grid: |
  XXXXXPXXX
  XXX     O
  XXXSX X2X
  XP    1 X
  XXXXDX XX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 50.00%'
