id: subtask_12
layout: monta_17
description: 'Blue: pickup item, Green: pickup item (monta_17)'
robot: 0
goals:
- kind: pickup_item
  target: [6, 4]
- kind: pickup_item
  target: [6, 4]
state:
  players:
  - position: [4, 2]
    orientation: [0, 1]
    held_object: null
  - position: [3, 1]
    orientation: [-1, 0]
    held_object: null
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
    cooking_tick: 5
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 5
  - name: onion
    position: [6, 4]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_both, instruction: I will pick up the onion}
