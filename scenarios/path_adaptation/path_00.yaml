id: path_00
layout: monta_20
description: 'Blue: pickup dish, Green: pot ingredient (monta_20)'
robot: 0
goals:
- kind: pickup_dish
  target: [0, 2]
- kind: pot_ingredient
  target: [4, 4]
state:
  players:
  - position: [5, 3]
    orientation: [-1, 0]
    held_object: null
  - position: [1, 1]
    orientation: [0, -1]
    held_object:
      name: tomato
      position: [1, 1]
  objects:
  - name: soup
    position: [4, 4]
    _ingredients:
    - name: onion
      position: [4, 4]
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
expected: {type: path_other, instruction: 'Could you adapt to location [2, 3]?'}
