name: ml_train_a_037
grid: |
  XXXXXXXXX
  XXXXXXX1P
  XXXXXX  X
  XXX X X X
  S   2   P
  X X XO  X
  XXXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 41.18%'
