name: train_a_008
grid: |
  XXXXXXPXX
  XX     XX
  XXS1XX  X
  XXX2XDX O
  XXXXP   X
  XXXXXXX X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 21.43%'
