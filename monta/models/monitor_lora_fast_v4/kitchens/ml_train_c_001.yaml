name: ml_train_c_001
grid: |
  XXOXXXXXXX
  X  X XXXXX
  X XX SDXXX
  X      XXX
  XX X12XXXX
  XX X XXXXX
  XXXXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 18.75%'
