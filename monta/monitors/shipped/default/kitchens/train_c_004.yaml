name: train_c_004
grid: |
  XXXXXXXXXX
  XXXXXXXX X
  XXX1XXX  O
  X 2  P X X
  XXPX     X
  XXXX D X S
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 38.89%'
