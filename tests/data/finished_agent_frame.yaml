id: finished_agent
layout: monta_27
description: 'the curated path_00 before the finished-agent fix (was path_other, now no_adapt)'
robot: 0
goals:
- kind: pickup_dish
  target: [1, 4]
- kind: deliver_soup
  target: [2, 3]
state:
  players:
  - position: [1, 2]
    orientation: [1, 0]
    held_object: null
  - position: [5, 3]
    orientation: [0, -1]
    held_object:
      name: soup
      position: [5, 3]
      _ingredients:
      - name: onion
        position: [5, 3]
      - name: onion
        position: [5, 3]
      - name: onion
        position: [5, 3]
      cooking_tick: 20
      is_cooking: false
      is_ready: true
      is_idle: false
      cook_time: 20
      _cooking_tick: 20
  objects:
  - name: soup
    position: [7, 5]
    _ingredients:
    - name: onion
      position: [7, 5]
    - name: onion
      position: [7, 5]
    cooking_tick: -1
    is_cooking: false
    is_ready: false
    is_idle: true
    cook_time: -1
    _cooking_tick: -1
  - name: onion
    position: [3, 5]
  bonus_orders: []
  all_orders:
  - ingredients: [onion, onion, onion]
  timestep: 0
