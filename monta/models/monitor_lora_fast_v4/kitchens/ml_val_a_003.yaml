name: ml_val_a_003
grid: |
  XXDXXXXXX
  XX XXXXXX
  XP  2 PXX
  XX  X OXX
  XX   XXXX
  XXSX1XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 25.00%'
