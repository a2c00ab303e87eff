name: pa_train_b_014
grid: |
  XXXXXXX
  XXX 1XX
  XS  D X
  X X  2X
  X   OXX
  XPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 33.33%'
