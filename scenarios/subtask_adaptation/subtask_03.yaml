id: subtask_03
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
  - position: [2, 4]
    orientation: [-1, 0]
    held_object: null
  - position: [7, 4]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [7, 5]
    _ingredients:
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    cooking_tick: 3
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 3
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_both, instruction: I will pick up the onion}
