name: pa_train_b_027
grid: |
  XXDXPXX
  XX1  SX
  XP O2XX
  XXX  XX
  XXXX XX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 37.50%'
