id: path_05
layout: monta_21
description: 'Blue: pickup tomato, Green: pot ingredient (monta_21)'
robot: 0
goals:
- kind: pickup_tomato
  target: [5, 1]
- kind: pot_ingredient
  target: [3, 1]
state:
  players:
  - position: [1, 3]
    orientation: [-1, 0]
    held_object: null
  - position: [4, 4]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [4, 4]
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_other, instruction: 'Could you adapt to location [4, 3]?'}
