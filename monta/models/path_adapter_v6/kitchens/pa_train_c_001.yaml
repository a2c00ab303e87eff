name: pa_train_c_001
grid: |
  XXXXXXXX
  XXXDXXXX
  XXX P 2S
  X   XX X
  XX X X X
  X1     X
  XXXXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 25.00%'
