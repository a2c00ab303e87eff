id: path_02
layout: monta_24
description: 'Blue: pickup tomato, Green: deliver soup (monta_24)'
robot: 0
goals:
- kind: pickup_tomato
  target: [3, 6]
- kind: deliver_soup
  target: [7, 1]
state:
  players:
  - position: [6, 2]
    orientation: [1, 0]
    held_object: null
  - position: [1, 3]
    orientation: [0, 1]
    held_object:
      name: soup
      position: [1, 3]
      _ingredients:
      - name: onion
        position: [1, 3]
      - name: tomato
        position: [1, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  objects:
  - name: soup
    position: [3, 0]
    _ingredients:
    - name: onion
      position: [3, 0]
    - name: tomato
      position: [3, 0]
    cooking_tick: 4
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 4
  - name: dish
    position: [7, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [3, 1]'}
