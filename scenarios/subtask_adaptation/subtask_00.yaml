id: subtask_00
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
  - position: [4, 1]
    orientation: [1, 0]
    held_object: null
  - position: [3, 1]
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
expected: {type: subtask_other, instruction: Please pick up the dish}
