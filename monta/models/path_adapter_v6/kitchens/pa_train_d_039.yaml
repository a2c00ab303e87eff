name: pa_train_d_039
grid: |
  XXSDXXXXX
  XX  12XXX
  P   X  XX
  XXX  PXXX
  XXXOXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 27.27%'
