name: pa_train_c_036
grid: |
  XXXXXPXX
  XX  2  X
  XXXX XXX
  XX S XXX
  XX1   XX
  XXX O XX
  XXXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 28.57%'
