name: pa_train_a_021
grid: |
  XXXXDX
  XX1  X
  P2XX X
  X    X
  X PO X
  XSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 27.27%'
