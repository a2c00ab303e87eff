id: path_16
layout: monta_23
description: 'Blue: pickup onion, Green: pickup dish (monta_23)'
robot: 0
goals:
- kind: pickup_onion
  target: [0, 1]
- kind: pickup_dish
  target: [5, 3]
state:
  players:
  - position: [5, 2]
    orientation: [1, 0]
    held_object: null
  - position: [2, 4]
    orientation: [0, -1]
    held_object: null
  objects:
  - name: soup
    position: [1, 0]
    _ingredients:
    - name: onion
      position: [1, 0]
    - name: tomato
      position: [1, 0]
    - name: tomato
      position: [1, 0]
    cooking_tick: 9
    is_cooking: true
    is_ready: false
    is_idle: false
    cook_time: 20
    _cooking_tick: 9
  - name: tomato
    position: [5, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_self, instruction: 'I will adapt to location [3, 2]'}
