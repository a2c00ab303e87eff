name: ml_train_a_043
grid: |
  XXXXXXXXX
  X XXXPXXX
  X  PX1XXX
  XX     XX
  XXX D XXX
  XX 2X OXX
  XXXSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
