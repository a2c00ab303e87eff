id: subtask_07
layout: monta_20
description: 'Blue: pickup onion, Green: pickup onion (monta_20)'
robot: 0
goals:
- kind: pickup_onion
  target: [6, 3]
- kind: pickup_onion
  target: [6, 3]
state:
  players:
  - position: [5, 2]
    orientation: [0, -1]
    held_object: null
  - position: [1, 2]
    orientation: [1, 0]
    held_object: null
  objects:
  - name: soup
    position: [4, 4]
    _ingredients:
    - name: onion
      position: [4, 4]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: subtask_other, instruction: Please pick up the tomato}
