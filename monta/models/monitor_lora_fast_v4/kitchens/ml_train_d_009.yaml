name: ml_train_d_009
grid: |
  XXXXOXX
  XXXX XX
  XXS   P
  XXXX DX
  XX  12X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
