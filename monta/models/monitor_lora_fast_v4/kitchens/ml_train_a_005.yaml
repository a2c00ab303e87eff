name: ml_train_a_005
grid: |
  XXXXXXXXX
  XD   XX O
  XXX  2  X
  XS  X XXX
  X  X P  X
  XX   1  X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 30.43%'
