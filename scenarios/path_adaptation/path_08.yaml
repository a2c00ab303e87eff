id: path_08
layout: monta_24
description: 'Blue: pickup tomato, Green: pot ingredient (monta_24)'
robot: 0
goals:
- kind: pickup_tomato
  target: [3, 6]
- kind: pot_ingredient
  target: [3, 0]
state:
  players:
  - position: [3, 1]
    orientation: [-1, 0]
    held_object: null
  - position: [1, 4]
    orientation: [0, 1]
    held_object:
      name: tomato
      position: [1, 4]
  objects:
  - name: soup
    position: [3, 0]
    _ingredients:
    - name: onion
      position: [3, 0]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [5, 3]'}
