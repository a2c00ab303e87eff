id: path_15
layout: monta_21
description: 'Blue: deliver soup, Green: pot ingredient (monta_21)'
robot: 0
goals:
- kind: deliver_soup
  target: [0, 1]
- kind: pot_ingredient
  target: [3, 1]
state:
  players:
  - position: [4, 2]
    orientation: [1, 0]
    held_object:
      name: soup
      position: [4, 2]
      _ingredients:
      - name: onion
        position: [4, 2]
      - name: tomato
        position: [4, 2]
      - name: tomato
        position: [4, 2]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  - position: [3, 2]
    orientation: [0, -1]
    held_object:
      name: onion
      position: [3, 2]
  objects:
  - name: soup
    position: [3, 1]
    _ingredients:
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
expected: {type: path_other, instruction: 'Could you adapt to location [1, 2]?'}
