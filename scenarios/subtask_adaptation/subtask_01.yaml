id: subtask_01
layout: monta_24
description: 'Blue: pickup onion, Green: pickup onion (monta_24)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 3]
- kind: pickup_onion
  target: [6, 3]
state:
  players:
  - position: [4, 1]
    orientation: [1, 0]
    held_object: null
  - position: [2, 3]
    orientation: [-1, 0]
    held_object: null
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: subtask_other, instruction: Please pick up the tomato}
