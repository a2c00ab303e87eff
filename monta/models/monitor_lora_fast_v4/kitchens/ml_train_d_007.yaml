name: ml_train_d_007
grid: |
  XXXXXXX
  XXXXXXX
  XXPXXPX
  XX 21 D
  XX   XX
  XXSXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 42.86%'
