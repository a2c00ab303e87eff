name: ml_train_a_041
grid: |
  XXXXXXXXX
  XO  XXXXX
  XXX 12 XX
  XX X XXXX
  X     XXX
  X P  XXXX
  XXXSDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 25.00%'
