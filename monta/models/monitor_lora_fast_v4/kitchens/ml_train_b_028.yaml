name: ml_train_b_028
grid: |
  XXXXXXXX
  XXD PXXX
  XXX2 SXX
  XXXX  XX
  XX  1 XX
  XXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 22.22%'
