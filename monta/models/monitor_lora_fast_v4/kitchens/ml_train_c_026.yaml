name: ml_train_c_026
grid: |
  XXXXXXXXXX
  XXXXXX XXX
  XXXSX2  XX
  XXX   O  X
  XXXXP   XX
  XXXXX1X  X
  XXXXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 40.00%'
