name: monta_22
grid: |
  XXXOXXXX
  X1     X
  XXXXXX D
  S    2 X
  X XXXXXX
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'MonTA benchmark layout 22. A 1-wide S-shaped corridor with the pot at its far dead end: the agents can never pass and must hand items over the middle counters.'
