id: subtask_05
layout: monta_27
description: 'Blue: pickup item, Green: pickup item (monta_27)'
robot: 0
goals:
- kind: pickup_item
  target: [1, 5]
- kind: pickup_item
  target: [1, 5]
state:
  players:
  - position: [5, 1]
    orientation: [-1, 0]
    held_object: null
  - position: [3, 4]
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
  - name: dish
    position: [1, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_self, instruction: I will pick up the onion}
