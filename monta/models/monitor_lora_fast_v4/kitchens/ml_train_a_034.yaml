name: ml_train_a_034
grid: |
  XXXXXXXXX
  XXO1   XX
  XXXXDX  X
  XXXXX   X
  XXXXXX PX
  XXXX2   X
  XXXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
