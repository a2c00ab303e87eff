id: path_17
layout: monta_25
description: 'Blue: pickup dish, Green: deliver soup (monta_25)'
robot: 0
goals:
- kind: pickup_dish
  target: [2, 5]
- kind: deliver_soup
  target: [8, 2]
state:
  players:
  - position: [7, 2]
    orientation: [0, 1]
    held_object: null
  - position: [4, 4]
    orientation: [0, 1]
    held_object:
      name: soup
      position: [4, 4]
      _ingredients:
      - name: onion
        position: [4, 4]
      - name: onion
        position: [4, 4]
      - name: onion
        position: [4, 4]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  objects:
  - name: soup
    position: [3, 5]
    _ingredients:
    - name: onion
      position: [3, 5]
    - name: onion
      position: [3, 5]
    - name: onion
      position: [3, 5]
    cooking_tick: 19
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 19
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [6, 4]'}
