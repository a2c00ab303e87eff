id: path_08
layout: monta_19
description: 'Blue: pot ingredient, Green: deliver soup (monta_19)'
robot: 0
goals:
- kind: pot_ingredient
  target: [1, 5]
- kind: deliver_soup
  target: [3, 0]
state:
  players:
  - position: [5, 1]
    orientation: [-1, 0]
    held_object:
      name: onion
      position: [5, 1]
  - position: [4, 4]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [4, 4]
      _ingredients:
      - name: onion
        position: [4, 4]
      - name: onion
        position: [4, 4]
      - name: onion
        position: [4, 4]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [5, 1]'}
