name: pa_train_d_050
grid: |
  XXXXXXXXX
  XXXXXX DX
  XXXX2X XX
  X      1O
  X X X   X
  XSXXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 26.67%'
