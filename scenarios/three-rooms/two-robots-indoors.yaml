# The two vacuums of two-robots.yaml in a problem the simulated home can live out (the sim's home
# has no outside): she has tea in r1, crosses r2 into r3, and either reads there for 19 minutes
# and comes back to r2 for TV (A1) or naps (A2). With her in r3 from minute 12, both robots clean
# at once, v1 in r1 and v2 in r2, and are docked again before she could be back in r2. Lived out by
# scenarios/three-rooms/two-robots-run.yaml.
#
#   cohabit plan scenarios/three-rooms/two-robots-indoors.yaml
#
problem: three-rooms-two-robots-indoors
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
robot-actions:
  - action: "robot-move(v: robot, to: location)"
    precondition: "adjacent(robot-in(v), to)"
    duration: 2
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
    duration: 19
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
