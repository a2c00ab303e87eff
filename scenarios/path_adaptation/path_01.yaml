id: path_01
layout: monta_17
description: 'Blue: deliver soup, Green: pickup dish (monta_17)'
robot: 0
goals:
- kind: deliver_soup
  target: [1, 0]
- kind: pickup_dish
  target: [4, 0]
state:
  players:
  - position: [2, 1]
    orientation: [0, 1]
    held_object:
      name: soup
      position: [2, 1]
      _ingredients:
      - name: onion
        position: [2, 1]
      - name: onion
        position: [2, 1]
      - name: onion
        position: [2, 1]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [1, 1]
    orientation: [1, 0]
    held_object: null
  objects:
  - name: soup
    position: [0, 1]
    _ingredients:
    - name: onion
      position: [0, 1]
    - name: onion
      position: [0, 1]
    - name: onion
      position: [0, 1]
    cooking_tick: 2
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 2
  - name: onion
    position: [0, 2]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [1, 2]'}
