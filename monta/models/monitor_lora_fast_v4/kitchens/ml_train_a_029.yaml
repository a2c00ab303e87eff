name: ml_train_a_029
grid: |
  XXXXDXXXX
  XXXX X XX
  XXXP    X
  XO2  XX S
  XXXX X 1X
  XXXXXXX X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
