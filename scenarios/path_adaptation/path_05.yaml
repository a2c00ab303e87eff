id: path_05
layout: monta_25
description: 'Blue: deliver soup, Green: pickup onion (monta_25)'
robot: 0
goals:
- kind: deliver_soup
  target: [8, 2]
- kind: pickup_onion
  target: [1, 5]
state:
  players:
  - position: [3, 2]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [3, 2]
      _ingredients:
      - name: onion
        position: [3, 2]
      - name: onion
        position: [3, 2]
      - name: onion
        position: [3, 2]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [1, 4]
    orientation: [0, -1]
    held_object: null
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
    cooking_tick: 6
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 6
  - name: onion
    position: [4, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_other, instruction: 'Could you adapt to location [5, 2]?'}
