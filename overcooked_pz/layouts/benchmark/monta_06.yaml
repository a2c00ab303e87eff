name: monta_06
grid: |
  XXXXXTXXSXX
  X         X
  X   D 1 XXX
  X     X  XX
  X X P   XXX
  X       2XX
  XXXXXXXXXXX
orders:
- [tomato, tomato, tomato]
notes: MonTA benchmark layout 6. Wide hall with a pot on a pillar; tomatoes and serving hang off the top right, reached through one-cell necks both agents use.
