name: ml_train_c_038
grid: |
  XXXXXXXXXX
  XXXX XXXXX
  XX X P XXX
  XX2    XXX
  X X 1 XXXX
  X   X OXXX
  XSDXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 29.41%'
