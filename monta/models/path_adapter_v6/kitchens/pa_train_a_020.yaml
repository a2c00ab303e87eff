name: pa_train_a_020
grid: |
  XXXXXX
  XXX XX
  XX 2PX
  XP  XX
  S   1O
  XXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 44.44%'
