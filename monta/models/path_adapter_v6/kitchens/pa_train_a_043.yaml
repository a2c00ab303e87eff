name: pa_train_a_043
grid: |
  XXXXXX
  X    X
  X2P1 X
  XX   S
  XXDOXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 40.00%'
