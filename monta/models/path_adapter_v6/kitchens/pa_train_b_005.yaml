name: pa_train_b_005
grid: |
  XXXXXXX
  XXX X1X
  P     X
  XXX2X D
  XXS X O
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 18.18%'
