id: subtask_19
layout: monta_23
description: 'Blue: pickup item, Green: pickup item (monta_23)'
robot: 0
goals:
- kind: pickup_item
  target: [3, 4]
- kind: pickup_item
  target: [3, 4]
state:
  players:
  - position: [1, 2]
    orientation: [0, 1]
    held_object: null
  - position: [7, 2]
    orientation: [0, -1]
    held_object: null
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
  - name: dish
    position: [3, 4]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the onion}
