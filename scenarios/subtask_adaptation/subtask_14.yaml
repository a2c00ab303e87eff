id: subtask_14
layout: monta_27
description: 'Blue: pickup onion, Green: pickup onion (monta_27)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 5]
- kind: pickup_onion
  target: [6, 5]
state:
  players:
  - position: [5, 4]
    orientation: [0, 1]
    held_object: null
  - position: [4, 3]
    orientation: [-1, 0]
    held_object: null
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
    cooking_tick: 15
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 15
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the dish}
