name: pa_train_a_007
grid: |
  XXXXXX
  XXXXXX
  S  PXX
  X  XXX
  D12XXX
  XOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 50.00%'
