id: subtask_18
layout: monta_18
description: 'Blue: serve soup, Green: serve soup (monta_18)'
robot: 0
goals:
- kind: serve_soup
  target: [5, 1]
- kind: serve_soup
  target: [5, 1]
state:
  players:
  - position: [1, 3]
    orientation: [1, 0]
    held_object:
      name: dish
      position: [1, 3]
  - position: [1, 2]
    orientation: [-1, 0]
    held_object:
      name: dish
      position: [1, 2]
  objects:
  - name: soup
    position: [5, 1]
    _ingredients:
    - name: tomato
      position: [5, 1]
    - name: tomato
      position: [5, 1]
    - name: tomato
      position: [5, 1]
    cooking_tick: 5
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 5
  - name: tomato
    position: [2, 3]
  bonus_orders: []
  all_orders:
  - ingredients: [tomato, tomato, tomato]
  timestep: 0
expected: {type: subtask_both, instruction: 'I will drop the dish onto the counter at (0, 3)'}
