# A test problem (tests/executor/joint_controller_test.cpp): scenarios/three-rooms/two-robots-indoors.yaml
# with v2 driving slowly (its moves take 3 minutes, v1's 2) and her reading for 25 minutes, so that
# the two robots' actions end at different minutes: v1 cleans r1 from minute 14, v2 cleans r2 from
# minute 15, and every decision for one robot falls while the other is busy. That is what a
# replan from busy robots (Problem::under_way, docs/planner.md D6) needs to be exercised.
#
#   cohabit plan tests/data/executor/two-robots-apart.yaml
#
problem: three-rooms-two-robots-apart
types:
  room: {}
  location: {includes: [room]}
  robot: {}
objects:
  room: [r1, r2, r3]
  location: [dock]
  robot: [v1, v2]
functions:
  robot-in(robot): location
  human-in: location
  dirt(room): int 0..9
  clean-cost(robot): int 0..9           # static: what a cleaning costs each robot
  adjacent(location, location): bool    # static: the places a robot moves between
  slow(robot): bool                     # static: the robot that drives in 3 minutes
robot-actions:
  - action: "robot-move(v: robot, to: location)"
    precondition: "not slow(v) and adjacent(robot-in(v), to)"
    duration: 2
    cost: 1
    effects: ["robot-in(v) := to"]
  - action: "robot-move-slow(v: robot, to: location)"
    precondition: "slow(v) and adjacent(robot-in(v), to)"
    duration: 3
    cost: 1
    effects: ["robot-in(v) := to"]
  - action: "robot-clean(v: robot, r: room)"
    precondition: "dirt(r) > 0 and robot-in(v) = r"
    duration: 10
    cost: clean-cost(v)
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: "robot-wait(v: robot)"
    duration: 2
    cost: 0
  - action: "robot-wait-long(v: robot)"
    duration: 10
    cost: 0
human-actions:
  - action: tea
    duration: 10
  - action: "go(to: location)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: read
    duration: 25
  - action: tv
    duration: 20
  - action: nap
    duration: 40
agendas:
  - {name: A1, probability: 0.5, actions: [tea, go(r2), go(r3), read, go(r2), tv]}
  - {name: A2, probability: 0.5, actions: [tea, go(r2), go(r3), nap]}
initial-state:
  robot-in(v1): dock
  robot-in(v2): dock
  human-in: r1
  dirt(r1): 1
  dirt(r2): 1
  dirt(r3): 0
  slow(v2): true
  clean-cost(v1): 2
  clean-cost(v2): 3
  adjacent(dock, r2): true
  adjacent(r2, dock): true
  adjacent(r1, r2): true
  adjacent(r2, r1): true
  adjacent(r2, r3): true
  adjacent(r3, r2): true
constraints:
  - name: never-in-the-residents-room
    formula: "forall v in robot: robot-in(v) != human-in"
  - name: one-robot-per-room
    formula: "forall v, w in robot: (v != w and robot-in(v) = robot-in(w)) implies robot-in(v) = dock"
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.3}
  - {name: r2-clean, formula: "dirt(r2) = 0", weight: 0.3}
  - {name: v1-docked, formula: "robot-in(v1) = dock", weight: 0.2}
  - {name: v2-docked, formula: "robot-in(v2) = dock", weight: 0.2}
require-agendas: completed
