name: ml_train_b_026
grid: |
  XXXXXXPX
  X XX1  X
  X    XXX
  X P D 2X
  XX    XX
  XXXOXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 31.25%'
