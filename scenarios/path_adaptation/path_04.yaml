id: path_04
layout: monta_24
description: 'Blue: deliver soup, Green: pickup tomato (monta_24)'
robot: 0
goals:
- kind: deliver_soup
  target: [7, 1]
- kind: pickup_tomato
  target: [3, 6]
state:
  players:
  - position: [2, 5]
    orientation: [1, 0]
    held_object:
      name: soup
      position: [2, 5]
      _ingredients:
      - name: onion
        position: [2, 5]
      - name: tomato
        position: [2, 5]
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
    position: [3, 0]
    _ingredients:
    - name: onion
      position: [3, 0]
    - name: tomato
      position: [3, 0]
    cooking_tick: 20
    is_cooking: false
    is_ready: true
    is_idle: false
    cook_time: 20
    _cooking_tick: 20
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [1, 3]'}
