id: path_05
layout: monta_19
description: 'Blue: pickup onion, Green: deliver soup (monta_19)'
robot: 0
goals:
- kind: pickup_onion
  target: [3, 0]
- kind: deliver_soup
  target: [4, 0]
state:
  players:
  - position: [7, 3]
    orientation: [-1, 0]
    held_object: null
  - position: [4, 1]
    orientation: [0, 1]
    held_object:
      name: soup
      position: [4, 1]
      _ingredients:
      - name: onion
        position: [4, 1]
      - name: onion
        position: [4, 1]
      - name: onion
        position: [4, 1]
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
expected: {type: path_other, instruction: 'Could you adapt to location [4, 2]?'}
