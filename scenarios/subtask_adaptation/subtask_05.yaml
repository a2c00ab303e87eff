id: subtask_05
layout: monta_27
description: 'Blue: pickup item, Green: pickup item (monta_27)'
robot: 0
goals:
- kind: pickup_item
  target: [8, 4]
- kind: pickup_item
  target: [8, 4]
state:
  players:
  - position: [4, 2]
    orientation: [0, 1]
    held_object: null
  - position: [7, 3]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: dish
    position: [8, 4]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the onion}
