id: subtask_11
layout: monta_24
description: 'Blue: serve soup, Green: serve soup (monta_24)'
robot: 0
goals:
- kind: serve_soup
  target: [3, 0]
- kind: serve_soup
  target: [3, 0]
state:
  players:
  - position: [2, 2]
    orientation: [0, 1]
    held_object:
      name: dish
      position: [2, 2]
  - position: [5, 3]
    orientation: [1, 0]
    held_object:
      name: dish
      position: [5, 3]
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
expected: {type: subtask_self, instruction: 'I will drop the dish onto the counter at (1, 2)'}
