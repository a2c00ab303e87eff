id: subtask_15
layout: monta_21
description: 'Blue: pickup dish, Green: pickup dish (monta_21)'
robot: 0
goals:
- kind: pickup_dish
  target: [1, 0]
- kind: pickup_dish
  target: [1, 0]
state:
  players:
  - position: [2, 4]
    orientation: [0, 1]
    held_object: null
  - position: [4, 2]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [3, 1]
    _ingredients:
    - name: onion
      position: [3, 1]
    - name: tomato
      position: [3, 1]
    - name: tomato
      position: [3, 1]
    cooking_tick: 3
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 3
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: subtask_both, instruction: I will pick up the onion}
