name: ml_train_d_033
grid: |
  XXXPXDX
  XXX   O
  XXXX XX
  XXS 21X
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 14.29%'
