id: path_11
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
  - position: [4, 1]
    orientation: [0, -1]
    held_object: null
  - position: [7, 1]
    orientation: [0, -1]
    held_object:
      name: tomato
      position: [7, 1]
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_self, instruction: 'I will adapt to location [4, 2]'}
