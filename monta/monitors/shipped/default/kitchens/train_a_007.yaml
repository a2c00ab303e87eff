name: train_a_007
grid: |
  XXXXXXXDX
  XXXX  X X
  XXXXX   O
  XXXX  X2X
  XXXXPXS X
  XXXXXP1 X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 25.00%'
