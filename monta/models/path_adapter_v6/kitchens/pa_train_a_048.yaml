name: pa_train_a_048
grid: |
  XSXXXX
  X 2XXX
  X1D XX
  O   XX
  XXX PX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 25.00%'
