name: train_d_002
grid: |
  XXXXOXX
  D 2   X
  XXXS XX
  XXX1  X
  XXXXX P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 20.00%'
