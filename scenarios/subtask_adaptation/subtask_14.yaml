id: subtask_14
layout: monta_25
description: 'Blue: pickup onion, Green: pickup onion (monta_25)'
robot: 0
goals:
- kind: pickup_onion
  target: [1, 5]
- kind: pickup_onion
  target: [1, 5]
state:
  players:
  - position: [5, 1]
    orientation: [-1, 0]
    held_object: null
  - position: [2, 1]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [3, 5]
    _ingredients:
    - name: onion
      position: [3, 5]
    - name: onion
      position: [3, 5]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the dish}
