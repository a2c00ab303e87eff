name: pa_train_a_017
grid: |
  XXXXXX
  X1 XDX
  XX X2X
  X    P
  X  X S
  XXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 36.36%'
