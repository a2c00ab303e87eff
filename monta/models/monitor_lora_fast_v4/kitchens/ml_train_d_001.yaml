name: ml_train_d_001
grid: |
  XPXXXXX
  O  XXXX
  X S2XXX
  X  1 XX
  XDX XXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 44.44%'
