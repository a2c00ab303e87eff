name: pa_train_d_009
grid: |
  XXXXXXXXX
  XXXX XXXX
  XXXX  XXX
  XX   PD O
  XXX 21  X
  XXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 33.33%'
