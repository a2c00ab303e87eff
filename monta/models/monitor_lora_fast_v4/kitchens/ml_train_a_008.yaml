name: ml_train_a_008
grid: |
  XXXXXXXXX
  XXXXXXXXX
  XXX X D X
  XXS X1X2X
  XXX     X
  XXXXX X P
  XXXXXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 30.77%'
