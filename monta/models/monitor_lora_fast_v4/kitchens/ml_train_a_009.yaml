name: ml_train_a_009
grid: |
  XXXXXXXXX
  XXXX D  X
  XX      S
  XXX XXX X
  XO1 X X X
  XXXX2   X
  XXXXXXPPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 31.58%'
