id: path_14
layout: monta_24
description: 'Blue: pot ingredient, Green: pickup tomato (monta_24)'
robot: 0
goals:
- kind: pot_ingredient
  target: [3, 0]
- kind: pickup_tomato
  target: [3, 6]
state:
  players:
  - position: [3, 5]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [3, 5]
  - position: [6, 2]
    orientation: [0, -1]
    held_object: null
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [5, 3]'}
