name: pa_train_d_006
grid: |
  XXXXXOXXX
  XXXXX XXX
  XXX   1XX
  XXXXX2X P
  XXX     X
  XXXDXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 16.67%'
