name: pa_train_a_024
grid: |
  XXXXXX
  XX1P S
  XX   X
  XXO  X
  X  2DX
  XXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 30.00%'
