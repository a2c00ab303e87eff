name: ml_train_c_032
grid: |
  XXXXXXXXXX
  XXXXXXXX X
  XXXXXXXX X
  XX XX X  X
  XP 2  X  O
  XXXD    1X
  XXXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 41.18%'
