id: path_19
layout: monta_23
description: 'Blue: deliver soup, Green: pot ingredient (monta_23)'
robot: 0
goals:
- kind: deliver_soup
  target: [8, 2]
- kind: pot_ingredient
  target: [1, 0]
state:
  players:
  - position: [1, 3]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [1, 3]
      _ingredients:
      - name: onion
        position: [1, 3]
      - name: onion
        position: [1, 3]
      - name: onion
        position: [1, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [7, 2]
    orientation: [-1, 0]
    held_object:
      name: tomato
      position: [7, 2]
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  - ingredients: [onion, tomato, tomato]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [3, 2]'}
