id: subtask_06
layout: monta_21
description: 'Blue: pot ingredient, Green: pot ingredient (monta_21)'
robot: 0
goals:
- kind: pot_ingredient
  target: [3, 1]
- kind: pot_ingredient
  target: [3, 1]
state:
  players:
  - position: [4, 4]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [4, 4]
  - position: [1, 4]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [1, 4]
  objects:
  - name: soup
    position: [3, 1]
    _ingredients:
    - name: onion
      position: [3, 1]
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
expected: {type: subtask_both, instruction: 'I will drop the onion onto the counter at (3, 4)'}
