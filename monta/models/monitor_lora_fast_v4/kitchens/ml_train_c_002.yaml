name: ml_train_c_002
grid: |
  XXXXXXXXXX
  XXO X  X P
  XXX 12XX X
  XS X X   X
  XX     X X
  XX XX X  D
  XXXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 21.74%'
