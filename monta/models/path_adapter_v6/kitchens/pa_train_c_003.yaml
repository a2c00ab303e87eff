name: pa_train_c_003
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXXXXXX
  XX   OXX
  XX2X DXX
  X    1SX
  XXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 50.00%'
