name: ml_train_c_042
grid: |
  XXXXXXXXXX
  XXO XXX2 X
  XXX XP  XX
  XXX    X P
  XXX SX   X
  XXXX   X1X
  XXXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 21.05%'
