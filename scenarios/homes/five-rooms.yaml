# The paper's second benchmark home (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "Second setup"):
# five rooms r1..r5 plus the robot's docking spot. The paper gives no geometry; here r1, r2, r3
# are a row of 4 m squares, r5 a square above r3, and r4 an L-shaped room above r1 and r2 (a
# polygon, so routes must turn around its inner corner). The doors make a loop
# r1-r2-r3-r5-r4-r1. Metres, x right, y up:
#
#   y=8 +----+            +--------+
#       | r4 |            |        |
#   y=6 |    +------------+   r5   |
#       |                 )        |
#   y=4 +--  --+-------+--+---  ---+
#       |  r1  )  r2   )    r3     |
#       |      | dock  |           |
#   y=0 +------+-------+-----------+
#      x=0    x=4     x=8        x=12
#
# Format: docs/simulator.md, "Floor plans". The same home is built in C++ in tests/sim/homes.h.
name: five-rooms

rooms:
  - {name: r1, rect: [0, 0, 4, 4]}
  - {name: r2, rect: [4, 0, 8, 4]}
  - {name: r3, rect: [8, 0, 12, 4]}
  - {name: r4, polygon: [[0, 4], [8, 4], [8, 6], [3, 6], [3, 8], [0, 8]]}
  - {name: r5, rect: [8, 4, 12, 8]}

doors:
  - {name: d12, rooms: [r1, r2], at: [4, 2], width: 0.9}
  - {name: d23, rooms: [r2, r3], at: [8, 2], width: 0.9}
  - {name: d14, rooms: [r1, r4], at: [2, 4], width: 0.9}
  - {name: d35, rooms: [r3, r5], at: [10, 4], width: 0.9}
  - {name: d45, rooms: [r4, r5], at: [8, 5], width: 0.9}

dock: {at: [6, 0.5], room: r2}
