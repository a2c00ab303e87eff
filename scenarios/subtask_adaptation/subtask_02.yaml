id: subtask_02
layout: monta_24
description: 'Blue: pickup tomato, Green: pickup tomato (monta_24)'
robot: 0
goals:
- kind: pickup_tomato
  target: [3, 6]
- kind: pickup_tomato
  target: [3, 6]
state:
  players:
  - position: [3, 1]
    orientation: [-1, 0]
    held_object: null
  - position: [6, 4]
    orientation: [0, 1]
    held_object: null
  objects:
  - name: soup
    position: [3, 0]
    _ingredients:
    - name: onion
      position: [3, 0]
    - name: tomato
      position: [3, 0]
    cooking_tick: 5
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 5
  - name: onion
    position: [5, 0]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the dish}
