name: pa_train_c_030
grid: |
  XXXOXXXX
  X X XXXX
  X1   XXX
  XDX X PX
  X   2 XX
  XXSX XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 28.57%'
