id: subtask_10
layout: monta_17
description: 'Blue: drop item, Green: drop item (monta_17)'
robot: 0
goals:
- kind: drop_item
  target: [1, 4]
- kind: drop_item
  target: [1, 4]
state:
  players:
  - position: [3, 3]
    orientation: [0, 1]
    held_object:
      name: onion
      position: [3, 3]
  - position: [6, 2]
    orientation: [0, 1]
    held_object:
      name: onion
      position: [6, 2]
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
    cooking_tick: 20
    is_cooking: false
    is_ready: true
    is_idle: false
    cook_time: 20
    _cooking_tick: 20
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_other, instruction: 'Please drop the onion onto the counter at (5, 2)'}
