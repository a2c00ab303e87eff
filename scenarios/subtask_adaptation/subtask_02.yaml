id: subtask_02
layout: monta_21
description: 'Blue: pickup tomato, Green: pickup onion (monta_21)'
robot: 0
goals:
- kind: pickup_tomato
  target: [5, 1]
- kind: pickup_onion
  target: [5, 2]
state:
  players:
  - position: [4, 2]
    orientation: [0, 1]
    held_object: null
  - position: [4, 1]
    orientation: [0, 1]
    held_object: null
  objects:
  - name: soup
    position: [3, 1]
    _ingredients:
    - name: onion
      position: [3, 1]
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
expected: {type: subtask_self, instruction: I will pick up the onion}
