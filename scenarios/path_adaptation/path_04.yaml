id: path_04
layout: monta_27
description: 'Blue: deliver soup, Green: pickup onion (monta_27)'
robot: 0
goals:
- kind: deliver_soup
  target: [2, 0]
- kind: pickup_onion
  target: [6, 5]
state:
  players:
  - position: [6, 4]
    orientation: [0, 1]
    held_object:
      name: soup
      position: [6, 4]
      _ingredients:
      - name: onion
        position: [6, 4]
      - name: onion
        position: [6, 4]
      - name: onion
        position: [6, 4]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [3, 1]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [7, 5]
    _ingredients:
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    cooking_tick: 12
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 12
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [4, 3]'}
