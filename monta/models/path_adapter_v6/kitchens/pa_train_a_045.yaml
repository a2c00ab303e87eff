name: pa_train_a_045
grid: |
  XXXXXX
  X  2XX
  XOX  X
  XX1X D
  P    X
  XSXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 9.09%'
