id: subtask_09
layout: monta_20
description: 'Blue: pickup tomato, Green: pickup tomato (monta_20)'
robot: 0
goals:
- kind: pickup_tomato
  target: [3, 0]
- kind: pickup_tomato
  target: [3, 0]
state:
  players:
  - position: [1, 1]
    orientation: [1, 0]
    held_object: null
  - position: [1, 2]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: soup
    position: [4, 4]
    _ingredients:
    - name: onion
      position: [4, 4]
    - name: tomato
      position: [4, 4]
    cooking_tick: 4
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 4
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: subtask_both, instruction: I will pick up the dish}
