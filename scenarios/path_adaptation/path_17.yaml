id: path_17
layout: monta_27
description: 'Blue: pickup onion, Green: deliver soup (monta_27)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 5]
- kind: deliver_soup
  target: [2, 0]
state:
  players:
  - position: [6, 1]
    orientation: [0, -1]
    held_object: null
  - position: [4, 3]
    orientation: [0, 1]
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
    cooking_tick: 20
    is_cooking: false
    is_ready: true
    is_idle: false
    cook_time: 20
    _cooking_tick: 20
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [6, 1]'}
