name: ml_train_c_012
grid: |
  XXXXXXDXXX
  XX  X    X
  X     X XX
  XXX X  X X
  X   2 X 1X
  X   X    X
  XXSOXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 50.00%'
