name: pa_train_d_032
grid: |
  XXXXXXXDX
  XX XX O X
  X  X  X1X
  XX      X
  X  X  X2X
  XSXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 31.58%'
