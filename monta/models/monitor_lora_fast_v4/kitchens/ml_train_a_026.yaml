name: ml_train_a_026
grid: |
  XXXXXXXXX
  X 2    DX
  S  P X  O
  XX 1X   X
  X  PXX XX
  XX   XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 36.36%'
