id: path_03
layout: monta_23
description: 'Blue: pickup tomato, Green: pot ingredient (monta_23)'
robot: 0
goals:
- kind: pickup_tomato
  target: [8, 3]
- kind: pot_ingredient
  target: [1, 0]
state:
  players:
  - position: [1, 2]
    orientation: [1, 0]
    held_object: null
  - position: [7, 3]
    orientation: [0, 1]
    held_object:
      name: onion
      position: [7, 3]
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [3, 2]'}
