name: pa_train_a_049
grid: |
  XOXXXX
  P XXXX
  X2 SXX
  X DXXX
  X 1XXX
  XPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 16.67%'
