id: subtask_15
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
  - position: [2, 1]
    orientation: [0, 1]
    held_object: null
  - position: [6, 1]
    orientation: [1, 0]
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
    cooking_tick: 20
    is_cooking: false
    is_ready: true
    is_idle: false
    cook_time: 20
    _cooking_tick: 20
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_both, instruction: I will pick up the onion}
