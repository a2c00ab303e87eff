id: subtask_03
layout: monta_25
description: 'Blue: drop item, Green: drop item (monta_25)'
robot: 0
goals:
- kind: drop_item
  target: [0, 3]
- kind: drop_item
  target: [0, 3]
state:
  players:
  - position: [1, 4]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [1, 4]
  - position: [1, 2]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [1, 2]
  objects:
  - name: soup
    position: [3, 5]
    _ingredients:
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
expected: {type: subtask_both, instruction: 'I will drop the onion onto the counter at (0, 4)'}
