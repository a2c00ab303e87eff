name: ml_train_a_038
grid: |
  XXXXXXXXX
  XXX X PXX
  XD    XXX
  XXX2XXXXX
  XX    SXX
  XXXO1XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 25.00%'
