id: subtask_16
layout: monta_18
description: 'Blue: pickup tomato, Green: pickup tomato (monta_18)'
robot: 0
goals:
- kind: pickup_tomato
  target: [5, 2]
- kind: pickup_tomato
  target: [5, 2]
state:
  players:
  - position: [4, 4]
    orientation: [0, 1]
    held_object: null
  - position: [2, 2]
    orientation: [1, 0]
    held_object: null
  objects:
  - name: soup
    position: [5, 1]
    _ingredients:
    - name: tomato
      position: [5, 1]
    - name: tomato
      position: [5, 1]
    - name: tomato
      position: [5, 1]
    cooking_tick: 20
    is_cooking: false
    is_ready: true
    is_idle: false
    cook_time: 20
    _cooking_tick: 20
  - name: dish
    position: [0, 3]
  bonus_orders: []
  all_orders:
  - ingredients: [tomato, tomato, tomato]
  timestep: 0
expected: {type: subtask_other, instruction: Please pick up the dish}
