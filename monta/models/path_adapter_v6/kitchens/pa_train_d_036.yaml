name: pa_train_d_036
grid: |
  XXXXXXXXX
  X2  XXXXX
  X X OXXXX
  X1  S XXX
  XDX    PX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 46.15%'
