name: ml_train_d_040
grid: |
  XXXXXXX
  XXXDXSX
  XXX P X
  XXX 2 X
  XX 1OXX
  XXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 14.29%'
