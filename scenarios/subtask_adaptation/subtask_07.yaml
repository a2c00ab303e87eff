id: subtask_07
layout: monta_27
description: 'Blue: pickup onion, Green: pickup onion (monta_27)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 4]
- kind: pickup_onion
  target: [6, 4]
state:
  players:
  - position: [6, 1]
    orientation: [0, 1]
    held_object: null
  - position: [1, 2]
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
expected: {type: subtask_other, instruction: Please pick up the dish}
