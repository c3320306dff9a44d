# The PEIS-Home: the apartment of the paper's full-system test (Cirillo, Karlsson & Saffiotti,
# ICAPS 2009, "A Full System Test Case", Figure 7). The paper gives no measurements; this is a
# plausible small flat with the paper's rooms: a living room, a bedroom, a bathroom, a kitchen and
# a hall joining them, and the robot's docking spot in the hall. Metres, x to the right, y up:
#
#   y=8 +----------+--------+------+----------------+
#       |          |        |      |                |
#       | bedroom  |bathroom)      )    kitchen     |
#       |          |        | hall |                |
#   y=4 +---  -----+--------+      |                |
#       |                   |      +----------------+ y=3
#       |    livingroom     )      |
#       |                   | dock |
#   y=0 +-------------------+------+
#      x=0        x=4     x=6.5  x=8.5             x=12
#
# Format: docs/simulator.md, "Floor plans". The same home is built in C++ in tests/sim/homes.h.
name: peis-home

rooms:
  - {name: livingroom, rect: [0, 0, 6.5, 4]}
  - {name: bedroom, rect: [0, 4, 4, 8]}
  - {name: bathroom, rect: [4, 4, 6.5, 8]}
  - {name: hall, rect: [6.5, 0, 8.5, 8]}
  - {name: kitchen, rect: [8.5, 3, 12, 8]}

doors:
  - {name: bedroom-door, rooms: [livingroom, bedroom], at: [2, 4], width: 0.9}
  - {name: living-door, rooms: [hall, livingroom], at: [6.5, 2], width: 0.9}
  - {name: bathroom-door, rooms: [hall, bathroom], at: [6.5, 6.5], width: 0.8}
  - {name: kitchen-door, rooms: [hall, kitchen], at: [8.5, 5], width: 0.9}

# `at` is the item's centre, `size` its footprint [width (x), depth (y)].
items:
  - {name: bed, kind: bed, at: [2, 6.8], size: [1.6, 2]}
  - {name: wardrobe, kind: cupboard, at: [3.6, 5], size: [0.6, 1.2]}
  - {name: couch, kind: couch, at: [3, 0.6], size: [2, 0.9]}
  - {name: tv, kind: tv, at: [3, 3.7], size: [1.2, 0.4]}
  - {name: sink, kind: other, at: [5.9, 7.7], size: [0.6, 0.4]}
  - {name: kitchen-table, kind: table, at: [10, 5.5], size: [1.2, 0.8]}
  - {name: chair-1, kind: chair, at: [10, 4.8], size: [0.45, 0.45]}
  - {name: chair-2, kind: chair, at: [10, 6.2], size: [0.45, 0.45]}
  - {name: fridge, kind: fridge, at: [11.6, 7.6], size: [0.7, 0.7]}
  - {name: stove, kind: stove, at: [10.4, 7.65], size: [0.6, 0.6]}

dock: {at: [7.5, 0.5], room: hall}
