name: train_d_003
grid: |
  XXXXXXX
  XXXX1 P
  XXX   D
  XXX 2XX
  XS  OXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 33.33%'
