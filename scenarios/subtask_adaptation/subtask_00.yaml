id: subtask_00
layout: monta_23
description: 'Blue: pickup onion, Green: pot ingredient (monta_23)'
robot: 0
goals:
- kind: pickup_onion
  target: [0, 1]
- kind: pot_ingredient
  target: [1, 0]
state:
  players:
  - position: [6, 1]
    orientation: [0, 1]
    held_object: null
  - position: [3, 2]
    orientation: [0, 1]
    held_object:
      name: tomato
      position: [3, 2]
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
expected: {type: subtask_other, instruction: 'Please drop the tomato onto the counter at (3, 0)'}
