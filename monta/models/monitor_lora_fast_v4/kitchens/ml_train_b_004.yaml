name: ml_train_b_004
grid: |
  XXXXXXXX
  XXXX SXX
  XXX 1 PX
  XXX2 XXX
  XX   XXX
  XXDXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 44.44%'
