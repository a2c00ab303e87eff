name: pa_train_a_009
grid: |
  XXXXXX
  XXXXXX
  XXXPSX
  X12  D
  XX   O
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 42.86%'
