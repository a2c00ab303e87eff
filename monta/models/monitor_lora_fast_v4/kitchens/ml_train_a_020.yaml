name: ml_train_a_020
grid: |
  XXXXDXXXX
  X      XX
  XX1XXO SX
  X  2 XXXX
  XX PXXXXX
  X  XXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 26.67%'
