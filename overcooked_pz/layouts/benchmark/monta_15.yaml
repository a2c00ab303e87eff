name: monta_15
grid: |
  XXXXXX
  X2   O
  X XX P
  XS1  D
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'MonTA benchmark layout 15. Tiny 1-wide hook corridor: every cell between the features is a bottleneck and the agents cannot pass each other.'
