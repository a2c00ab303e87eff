name: ml_train_a_042
grid: |
  XXXXXXXXX
  XXO X2XXX
  P     1XX
  XXX XXDXX
  XXX  XXXX
  XXXX    S
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 13.33%'
