id: subtask_01
layout: monta_27
description: 'Blue: pickup dish, Green: pickup dish (monta_27)'
robot: 0
goals:
- kind: pickup_dish
  target: [1, 4]
- kind: pickup_dish
  target: [1, 4]
state:
  players:
  - position: [2, 2]
    orientation: [1, 0]
    held_object: null
  - position: [5, 3]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: soup
    position: [7, 5]
    _ingredients:
    - name: onion
      position: [7, 5]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  - name: onion
    position: [5, 2]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_other, instruction: 'Please pick up the onion from the counter at (5, 2)'}
