id: path_12
layout: monta_26
description: 'Blue: pickup onion, Green: pot ingredient (monta_26)'
robot: 0
goals:
- kind: pickup_onion
  target: [0, 1]
- kind: pot_ingredient
  target: [7, 1]
state:
  players:
  - position: [6, 4]
    orientation: [0, 1]
    held_object: null
  - position: [2, 1]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [2, 1]
  objects:
  - name: onion
    position: [0, 2]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [6, 2]'}
