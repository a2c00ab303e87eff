name: ml_train_c_015
grid: |
  XXXXXXXXXX
  XXXXXXXXXX
  XXXXX X1 X
  D XX 2  OX
  X   XX XXX
  XXX     XX
  XXXXSPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 23.53%'
