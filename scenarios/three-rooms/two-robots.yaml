# One resident and two vacuum cleaners in the three-room home (docs/planner.md, "Semantics beyond
# the paper", D6): r1 - r2 - r3 in a row, the robots' dock off r2 (its own location, which the
# resident never enters) and the front door in r2 too. The robots are the objects of type `robot`
# (v1, v2); each robot action names the acting robot as its first parameter. v2 is the older
# model: its cleaning costs 3 where v1's costs 2.
#
# The resident has tea in r1, which is dirty, then crosses r2 (dirty as well) and either goes out
# for a 19-minute walk (A1) or naps in r3 (A2); each walk is seen. Either way the robots may enter
# r1 and r2 only once she has left them, and no robot may share a room with her or with the other
# robot. When she goes out, she is back in r2 at minute 32 to watch TV: a lone robot cannot clean
# both rooms (20 minutes of cleaning) and be out of r1 and r2 by then, so the policy sends v1 to r1
# and v2 to r2 together, and v1 waits in r1 for v2 to leave r2 before it goes home through r2.
# When she naps, v1 has time to clean both alone and, being the cheaper, does; v2 stays docked.
# So the policy branches at minute 12 on where she was seen to go (v1 has set out for r2 at
# minute 10, arriving as she leaves it). Value 1, cost 9.5; v1 alone would reach 0.85 (under A1
# it could clean r2 only).
#
#   cohabit plan scenarios/three-rooms/two-robots.yaml
#
problem: three-rooms-two-robots
types:
  room: {}
  location: {includes: [room]}
  robot: {}
objects:
  room: [r1, r2, r3]
  location: [dock, out]   # out: outside the home, beyond the front door in r2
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
  - action: walk
    duration: 19
  - action: tv
    duration: 20
  - action: nap
    duration: 40
agendas:
  - {name: A1, probability: 0.5, actions: [tea, go(r2), go(out), walk, go(r2), tv]}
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
