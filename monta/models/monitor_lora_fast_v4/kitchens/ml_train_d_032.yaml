name: ml_train_d_032
grid: |
  XXXXOXX
  XXXS  X
  XXP 21X
  XXXX  X
  XXXXDXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 42.86%'
