name: ml_train_c_035
grid: |
  XXXXXXXXXX
  XXXX2X OXX
  XXX    SXX
  XXXX  X  X
  XXXP1X  DX
  XXX     XX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 38.89%'
