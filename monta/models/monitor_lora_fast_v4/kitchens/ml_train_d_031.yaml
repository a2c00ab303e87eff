name: ml_train_d_031
grid: |
  XXXXXXX
  XX2XS1X
  XX    X
  XXX X D
  XXXP  O
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 40.00%'
