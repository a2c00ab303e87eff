name: pa_train_b_019
grid: |
  XXXXXXX
  XXXXXXX
  XXXX1 S
  XO 2X X
  XD    X
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 22.22%'
