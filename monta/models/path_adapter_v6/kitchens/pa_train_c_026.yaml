name: pa_train_c_026
grid: |
  XXXXXXXX
  XXXXP2 X
  XXXX D X
  XXX 1  S
  XXX  X O
  XXX XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 41.67%'
