name: ml_train_a_032
grid: |
  XXXXXSXXX
  XXXXX XXX
  XXXXX PXX
  XX21   XX
  XXXXX XXX
  XX    DXX
  XXPXOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 25.00%'
