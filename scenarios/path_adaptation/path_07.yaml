id: path_07
layout: monta_17
description: 'Blue: pickup onion, Green: pot ingredient (monta_17)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 0]
- kind: pot_ingredient
  target: [0, 1]
state:
  players:
  - position: [1, 2]
    orientation: [0, 1]
    held_object: null
  - position: [2, 2]
    orientation: [1, 0]
    held_object:
      name: onion
      position: [2, 2]
  objects:
  - name: dish
    position: [3, 0]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [1, 2]'}
