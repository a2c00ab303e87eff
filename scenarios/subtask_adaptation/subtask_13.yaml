id: subtask_13
layout: monta_19
description: 'Blue: pot ingredient, Green: pot ingredient (monta_19)'
robot: 0
goals:
- kind: pot_ingredient
  target: [1, 5]
- kind: pot_ingredient
  target: [1, 5]
state:
  players:
  - position: [1, 4]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [1, 4]
  - position: [5, 2]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [5, 2]
  objects:
  - name: soup
    position: [1, 5]
    _ingredients:
    - name: onion
      position: [1, 5]
    - name: onion
      position: [1, 5]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: subtask_other, instruction: 'Please drop the onion onto the counter at (4, 2)'}
