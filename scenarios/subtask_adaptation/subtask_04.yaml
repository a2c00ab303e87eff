id: subtask_04
layout: monta_24
description: 'Blue: pot ingredient, Green: pickup onion (monta_24)'
robot: 0
goals:
- kind: pot_ingredient
  target: [3, 0]
- kind: pickup_onion
  target: [6, 3]
state:
  players:
  - position: [6, 2]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [6, 2]
  - position: [4, 1]
    orientation: [0, 1]
    held_object: null
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: subtask_other, instruction: Please pick up the tomato}
