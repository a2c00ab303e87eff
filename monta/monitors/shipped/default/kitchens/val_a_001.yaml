name: val_a_001
grid: |
  XXXOXXXXX
  X 2  X  X
  XXX X   X
  X      PX
  X XX P  X
  X    1X S
  XXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50001, 9x7): fluency 50.00%'
