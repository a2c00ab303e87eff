name: train_a_003
grid: |
  XXXXXXXOX
  XXXDX   X
  XXX1   XX
  XXXXX XXX
  XXXXX 2 X
  XXXP   XX
  XXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 28.57%'
