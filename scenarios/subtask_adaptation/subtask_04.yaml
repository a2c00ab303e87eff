id: subtask_04
layout: monta_17
description: 'Blue: serve soup, Green: serve soup (monta_17)'
robot: 0
goals:
- kind: serve_soup
  target: [0, 1]
- kind: serve_soup
  target: [0, 1]
state:
  players:
  - position: [6, 1]
    orientation: [0, -1]
    held_object:
      name: dish
      position: [6, 1]
  - position: [5, 3]
    orientation: [0, -1]
    held_object:
      name: dish
      position: [5, 3]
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
    cooking_tick: 13
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 13
  - name: onion
    position: [4, 3]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_other, instruction: 'Please drop the dish onto the counter at (5, 2)'}
