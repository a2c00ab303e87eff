id: path_10
layout: monta_27
description: 'Blue: deliver soup, Green: pot ingredient (monta_27)'
robot: 0
goals:
- kind: deliver_soup
  target: [2, 3]
- kind: pot_ingredient
  target: [7, 5]
state:
  players:
  - position: [6, 3]
    orientation: [-1, 0]
    held_object:
      name: soup
      position: [6, 3]
      _ingredients:
      - name: onion
        position: [6, 3]
      - name: onion
        position: [6, 3]
      - name: onion
        position: [6, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [4, 3]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [4, 3]
  objects: []
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
expected: {type: path_other, instruction: 'Could you adapt to location [4, 2]?'}
