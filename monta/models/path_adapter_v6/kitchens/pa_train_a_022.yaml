name: pa_train_a_022
grid: |
  XXXXXX
  X1 OXX
  D 2PXX
  X  SXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
