name: pa_train_b_029
grid: |
  XOXXXXX
  X  XXXX
  X XXXXX
  P X2SXX
  X  1 XX
  XPDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 33.33%'
