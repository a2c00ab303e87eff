name: ml_train_a_040
grid: |
  XXXXSXXXX
  XXX   X1X
  XXXXX   X
  XXXD2 X P
  XXXXXX  O
  XXXXXX XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 23.08%'
