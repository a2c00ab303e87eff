name: pa_train_d_001
grid: |
  XXXXXXXXX
  XXX XXXXX
  XXD XXXPX
  XX 1S2  X
  XXP   X X
  XXXOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 27.27%'
