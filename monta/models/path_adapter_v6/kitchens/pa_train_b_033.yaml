name: pa_train_b_033
grid: |
  XXXXXXX
  XXXXXXX
  XXD 1 S
  XXO2  P
  XXXP XX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 42.86%'
