name: ml_train_c_011
grid: |
  XXXXOXXXXX
  XXXX  2 XX
  XXXXX X  X
  XXXX  X XX
  XXXD S  1X
  XXXXXP XXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 13.33%'
