name: pa_train_c_011
grid: |
  XXXXXXXX
  X  O XXX
  X XX XXX
  D     1P
  X2XXS XX
  X    XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 23.53%'
