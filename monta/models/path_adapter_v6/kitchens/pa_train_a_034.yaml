name: pa_train_a_034
grid: |
  XSXXXX
  P   XX
  X1 XXX
  XO2PXX
  X   XX
  XXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 44.44%'
