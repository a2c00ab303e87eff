name: pa_train_b_001
grid: |
  XSXXXXX
  D X XXX
  X   XXX
  X  OX X
  X 21  X
  XPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 30.77%'
