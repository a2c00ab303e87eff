id: path_13
layout: monta_26
description: 'Blue: deliver soup, Green: pickup onion (monta_26)'
robot: 0
goals:
- kind: deliver_soup
  target: [5, 0]
- kind: pickup_onion
  target: [0, 1]
state:
  players:
  - position: [4, 3]
    orientation: [-1, 0]
    held_object:
      name: soup
      position: [4, 3]
      _ingredients:
      - name: onion
        position: [4, 3]
      - name: tomato
        position: [4, 3]
      - name: tomato
        position: [4, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [5, 1]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [7, 1]
    _ingredients:
    - name: onion
      position: [7, 1]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [4, 3]'}
