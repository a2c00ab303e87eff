id: subtask_13
layout: monta_26
description: 'Blue: pot ingredient, Green: pickup onion (monta_26)'
robot: 0
goals:
- kind: pot_ingredient
  target: [7, 1]
- kind: pickup_onion
  target: [0, 1]
state:
  players:
  - position: [6, 2]
    orientation: [1, 0]
    held_object:
      name: onion
      position: [6, 2]
  - position: [6, 4]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: soup
    position: [7, 1]
    _ingredients:
    - name: onion
      position: [7, 1]
    - name: onion
      position: [7, 1]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  - name: tomato
    position: [0, 2]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: subtask_other, instruction: Please pick up the dish}
