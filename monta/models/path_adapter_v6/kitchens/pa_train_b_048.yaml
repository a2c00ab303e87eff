name: pa_train_b_048
grid: |
  XXXXXXX
  XDPXXXX
  X  XXXX
  X1   OX
  X2  XXX
  XXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 44.44%'
