name: pa_train_d_034
grid: |
  XXXXPXXXX
  X12   XXX
  X   X XXX
  O P  XXXX
  XXXX SXXX
  XXXXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 30.77%'
