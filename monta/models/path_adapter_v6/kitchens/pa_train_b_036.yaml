name: pa_train_b_036
grid: |
  XXXXSXX
  XX 1  D
  XX  XXX
  XXP  XX
  XXX2 XX
  XXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 40.00%'
