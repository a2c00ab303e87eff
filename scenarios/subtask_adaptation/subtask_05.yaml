id: subtask_05
layout: monta_26
description: 'Blue: pickup onion, Green: pickup tomato (monta_26)'
robot: 0
goals:
- kind: pickup_onion
  target: [0, 1]
- kind: pickup_tomato
  target: [6, 0]
state:
  players:
  - position: [2, 4]
    orientation: [0, 1]
    held_object: null
  - position: [6, 4]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: soup
    position: [7, 1]
    _ingredients:
    - name: onion
      position: [7, 1]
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
expected: {type: subtask_self, instruction: I will pick up the dish}
