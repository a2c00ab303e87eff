name: ml_train_a_001
grid: |
  XXXXXXPXX
  XXXXXX1 X
  XXXXXXX X
  XXXX X2 D
  X  X    O
  XP   X XX
  XXXSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 31.25%'
