name: pa_train_c_043
grid: |
  XXXXXXXX
  XXX12X X
  X      O
  X XDX XX
  X XXXSXX
  XPXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 25.00%'
