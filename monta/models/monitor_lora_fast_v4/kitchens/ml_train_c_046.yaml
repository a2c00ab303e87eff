name: ml_train_c_046
grid: |
  XXXXXXXXXX
  XXXX XXXXX
  XXX  2OXXX
  X    X XXX
  XSXX   1DX
  P      XXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 42.11%'
