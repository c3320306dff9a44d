# The paper's first benchmark home (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "First setup"):
# three rooms r1, r2, r3 plus the robot's docking spot. The paper gives no geometry; here the
# rooms are 4 m squares in an L, so the doors face both ways. Metres, x right, y up:
#
#   y=8        +-------+
#              |  r3   |
#   y=4 +------+--   --+
#       |  r1  )  r2   |
#       |      |  dock |
#   y=0 +------+-------+
#      x=0    x=4     x=8
#
# Format: docs/simulator.md, "Floor plans". The same home is built in C++ in tests/sim/homes.h.
name: three-rooms

rooms:
  - {name: r1, rect: [0, 0, 4, 4]}
  - {name: r2, rect: [4, 0, 8, 4]}
  - {name: r3, rect: [4, 4, 8, 8]}

doors:
  - {name: d12, rooms: [r1, r2], at: [4, 2], width: 0.9}
  - {name: d23, rooms: [r2, r3], at: [6, 4], width: 0.9}

dock: {at: [7.5, 0.5], room: r2}
