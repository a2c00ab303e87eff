name: pa_train_c_047
grid: |
  XXXXPXSX
  XXX    X
  XXX XXXX
  XX2 XXDX
  XXX    X
  XXXP1OXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 16.67%'
