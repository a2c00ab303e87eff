name: ml_train_b_011
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXPDXXX
  X P2 X X
  O 1    S
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 30.00%'
