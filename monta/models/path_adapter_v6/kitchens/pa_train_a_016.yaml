name: pa_train_a_016
grid: |
  XXXXXX
  X  D P
  XS   O
  X1X XX
  X  2 X
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 25.00%'
