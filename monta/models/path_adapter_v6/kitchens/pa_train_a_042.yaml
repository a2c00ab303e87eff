name: pa_train_a_042
grid: |
  XXXXXX
  XODXXX
  P  PXX
  S 2XXX
  XX 1XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 16.67%'
