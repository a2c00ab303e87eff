name: pa_train_a_008
grid: |
  XXXDXX
  P2   X
  X 1S X
  XXX  X
  XXXOXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 22.22%'
