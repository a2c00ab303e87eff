name: ml_train_a_050
grid: |
  XXXXSXXXX
  XX O 1XXX
  X      XX
  XX X XXPX
  XXX   2 X
  XXXX X PX
  XXXXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 44.44%'
