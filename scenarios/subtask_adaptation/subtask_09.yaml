id: subtask_09
layout: monta_26
description: 'Blue: pickup tomato, Green: pickup tomato (monta_26)'
robot: 0
goals:
- kind: pickup_tomato
  target: [6, 0]
- kind: pickup_tomato
  target: [6, 0]
state:
  players:
  - position: [5, 4]
    orientation: [0, 1]
    held_object: null
  - position: [3, 4]
    orientation: [1, 0]
    held_object: null
  objects:
  - name: soup
    position: [7, 1]
    _ingredients:
    - name: onion
      position: [7, 1]
    - name: tomato
      position: [7, 1]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  - name: tomato
    position: [5, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: subtask_both, instruction: 'I will pick up the tomato from the counter at (5, 5)'}
