name: ml_train_a_022
grid: |
  XXXXXXXDX
  XXXO  2 S
  XXXX  X P
  XXXP X 1X
  XXXXXX  X
  XXXXXXX X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 38.46%'
