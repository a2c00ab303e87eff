id: subtask_17
layout: monta_23
description: 'Blue: drop item, Green: drop item (monta_23)'
robot: 0
goals:
- kind: drop_item
  target: [2, 0]
- kind: drop_item
  target: [2, 0]
state:
  players:
  - position: [1, 1]
    orientation: [1, 0]
    held_object:
      name: onion
      position: [1, 1]
  - position: [7, 3]
    orientation: [0, 1]
    held_object:
      name: tomato
      position: [7, 3]
  objects:
  - name: soup
    position: [1, 0]
    _ingredients:
    - name: onion
      position: [1, 0]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: subtask_self, instruction: 'I will put the onion into the pot at (1, 0)'}
