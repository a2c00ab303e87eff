name: ml_train_d_012
grid: |
  XXXXXXX
  XXXP  O
  XXXX2 S
  XXXX DX
  XP1   X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 33.33%'
