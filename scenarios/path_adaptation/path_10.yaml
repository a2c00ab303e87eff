id: path_10
layout: monta_27
description: 'Blue: pickup dish, Green: pot ingredient (monta_27)'
robot: 0
goals:
- kind: pickup_dish
  target: [8, 3]
- kind: pot_ingredient
  target: [7, 5]
state:
  players:
  - position: [2, 1]
    orientation: [0, -1]
    held_object: null
  - position: [4, 1]
    orientation: [1, 0]
    held_object:
      name: onion
      position: [4, 1]
  objects:
  - name: soup
    position: [7, 5]
    _ingredients:
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_other, instruction: 'Could you adapt to location [4, 3]?'}
