name: pa_train_a_036
grid: |
  XXXXXX
  XXXXPX
  XD   X
  XX2 SX
  XXX 1X
  XXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 14.29%'
