id: path_06
layout: monta_18
description: 'Blue: pot ingredient, Green: pickup dish (monta_18)'
robot: 0
goals:
- kind: pot_ingredient
  target: [5, 1]
- kind: pickup_dish
  target: [1, 0]
state:
  players:
  - position: [1, 3]
    orientation: [0, -1]
    held_object:
      name: tomato
      position: [1, 3]
  - position: [4, 1]
    orientation: [-1, 0]
    held_object: null
  objects:
  - name: soup
    position: [5, 1]
    _ingredients:
    - name: tomato
      position: [5, 1]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  bonus_orders: []
  all_orders:
  - ingredients: [tomato, tomato, tomato]
  timestep: 0
expected: {type: path_self, instruction: 'I will adapt to location [1, 2]'}
