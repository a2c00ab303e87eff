name: pa_train_a_031
grid: |
  XXXXOX
  XX2 1D
  S    P
  XXXXXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 42.86%'
