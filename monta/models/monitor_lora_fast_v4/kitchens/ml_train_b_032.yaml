name: ml_train_b_032
grid: |
  XXXXXXXX
  XXSXXXXX
  X  DXOXX
  X2X1  XX
  P    XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 20.00%'
