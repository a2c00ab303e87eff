name: ml_train_c_045
grid: |
  XXXXXXXXXX
  XXXXXXXXXX
  XXXXP  XXX
  XXX  1XXXX
  XXXSD  2 X
  XX     X X
  XXXXOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 33.33%'
