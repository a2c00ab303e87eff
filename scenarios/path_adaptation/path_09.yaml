id: path_09
layout: monta_27
description: 'Blue: deliver soup, Green: pickup onion (monta_27)'
robot: 0
goals:
- kind: deliver_soup
  target: [2, 0]
- kind: pickup_onion
  target: [6, 5]
state:
  players:
  - position: [5, 4]
    orientation: [1, 0]
    held_object:
      name: soup
      position: [5, 4]
      _ingredients:
      - name: onion
        position: [5, 4]
      - name: onion
        position: [5, 4]
      - name: onion
        position: [5, 4]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [6, 1]
    orientation: [1, 0]
    held_object: null
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_both, instruction: 'I will adapt to location [4, 3]'}
