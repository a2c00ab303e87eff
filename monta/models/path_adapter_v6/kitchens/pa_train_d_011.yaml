name: pa_train_d_011
grid: |
  XXXDXXXXX
  X1 2  XXX
  XX XXXXXX
  O     XXX
  P X XXXXX
  XSXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 30.77%'
