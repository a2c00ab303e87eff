name: monta_05
grid: |
  XXXXSXXXXX
  XX       X
  XX      DX
  XP1 X    X
  XX X X   P
  XXX2     X
  XXXXOXXXXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 5. Open room with a pot at each end; the left pot bay and the onion passage at the bottom are single-file, where the agents' routes meet.
