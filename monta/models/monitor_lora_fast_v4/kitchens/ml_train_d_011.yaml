name: ml_train_d_011
grid: |
  XXXXXPX
  XXXX  X
  X 2  1X
  XXX X O
  X     D
  XSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 42.86%'
