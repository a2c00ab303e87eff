name: pa_train_b_047
grid: |
  XXXXOXX
  XXXX  X
  XXXX1 P
  XXXD2 X
  XXXS XX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 42.86%'
