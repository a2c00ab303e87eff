id: path_09
layout: monta_24
description: 'Blue: pot ingredient, Green: deliver soup (monta_24)'
robot: 0
goals:
- kind: pot_ingredient
  target: [3, 0]
- kind: deliver_soup
  target: [7, 1]
state:
  players:
  - position: [1, 3]
    orientation: [-1, 0]
    held_object:
      name: tomato
      position: [1, 3]
  - position: [2, 2]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [2, 2]
      _ingredients:
      - name: onion
        position: [2, 2]
      - name: tomato
        position: [2, 2]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  objects:
  - name: dish
    position: [6, 6]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [1, 3]'}
