id: subtask_06
layout: monta_21
description: 'Blue: pot ingredient, Green: pickup onion (monta_21)'
robot: 0
goals:
- kind: pot_ingredient
  target: [3, 1]
- kind: pickup_onion
  target: [5, 2]
state:
  players:
  - position: [2, 1]
    orientation: [1, 0]
    held_object:
      name: tomato
      position: [2, 1]
  - position: [1, 2]
    orientation: [0, -1]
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
expected: {type: subtask_both, instruction: 'I will drop the tomato onto the counter at (2, 3)'}
