name: pa_train_a_028
grid: |
  XXXXSX
  X    X
  X2O  X
  X 1X X
  D   XX
  XXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 30.77%'
