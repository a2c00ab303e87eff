name: pa_train_d_035
grid: |
  XXXXXXXSX
  X X  1P X
  X  D X  X
  X 2     X
  X  O  X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 50.00%'
