name: monta_01
grid: |
  XXXXDXXXXXX
  XXX   XXXXX
  X     PXXXX
  X      XXXX
  X   P 2  XX
  X       XXX
  X        XX
  X   1  S XX
  XXXXXXXXOXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 1. Large open hall with a pot on a central pillar; the dish alcove at the top, one dead-end pocket and the serving/onion corner at the bottom right are the only single-file spots.
