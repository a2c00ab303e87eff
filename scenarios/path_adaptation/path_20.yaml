id: path_20
layout: monta_25
description: 'Blue: deliver soup, Green: pickup dish (monta_25)'
robot: 0
goals:
- kind: deliver_soup
  target: [8, 2]
- kind: pickup_dish
  target: [2, 5]
state:
  players:
  - position: [4, 3]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [4, 3]
      _ingredients:
      - name: onion
        position: [4, 3]
      - name: onion
        position: [4, 3]
      - name: onion
        position: [4, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [7, 3]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [3, 5]
    _ingredients:
    - name: onion
      position: [3, 5]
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
expected: {type: path_both, instruction: 'I will adapt to location [5, 2]'}
