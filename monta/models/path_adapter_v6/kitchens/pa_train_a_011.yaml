name: pa_train_a_011
grid: |
  XXXPXX
  XXX 2X
  XSX  X
  X 1X X
  X    X
  XODXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 27.27%'
