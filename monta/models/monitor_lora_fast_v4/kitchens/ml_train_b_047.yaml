name: ml_train_b_047
grid: |
  XXXXXXXX
  XXXXXOXX
  XXXXX  D
  XXX 2 XX
  XXXP1  X
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 37.50%'
