name: pa_train_c_029
grid: |
  XXXXXXXX
  X POXXXX
  X2X SXXX
  X    DXX
  X XX1 XX
  XXXXPXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 30.00%'
