name: pa_train_c_006
grid: |
  XXPPXXXX
  XX   OXX
  XS    XX
  XX  X XX
  XX2X1 XX
  XXXXDXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 46.15%'
