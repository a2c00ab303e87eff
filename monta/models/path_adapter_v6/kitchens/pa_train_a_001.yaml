name: pa_train_a_001
grid: |
  XXXXXX
  XXXOXX
  XXP 1X
  XX  XX
  XXD2 P
  XXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
