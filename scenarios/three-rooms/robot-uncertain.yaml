# The three-room problem of problem.yaml with the robot's own durations uncertain (docs/planner.md,
# D3): a move takes 2 minutes, sometimes 3 (a door to wait at, a rug to cross), and cleaning r1
# takes about 10 minutes, a 3-point normal with sigma 3 (how dirty the floor is). The robot knows
# when its action ended, so the policy branches on the end time as on what it observes: after a
# long clean it meets the human's schedule later, and may have to wait where a short clean would
# let it go home.
#
#   cohabit plan scenarios/three-rooms/robot-uncertain.yaml
problem: three-rooms-vacuum-robot-uncertain
types:
  room: {}
  location: {includes: [room]}
objects:
  room: [r1, r2, r3]
  location: [dock]
functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..9
robot-actions:
  - action: "robot-move(to: location)"
    precondition: "not (robot-in = to) and not (robot-in = r1 and to = r3) and not (robot-in = r3 and to = r1)"
    duration: {2: 0.8, 3: 0.2}
    cost: 1
    effects: ["robot-in := to"]
  - action: "robot-clean(r: room)"
    precondition: "dirt(r) > 0 and robot-in = r"
    duration: {normal: 10, sigma: 3, points: 3}
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: robot-wait
    duration: 2
    cost: 0
human-actions:
  - action: tea
    duration: 10
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: read
    duration: 20
  - action: read-long
    duration: 24
  - action: nap
    duration: 10
  - action: long-nap
    duration: 30
agendas:
  - {name: A1, probability: 0.4, actions: [tea, go(r2), read, go(r3), nap]}
  - {name: A2, probability: 0.4, actions: [tea, long-nap]}
  - {name: A3, probability: 0.2, actions: [tea, go(r2), read-long, go(r3), nap]}
initial-state:
  robot-in: dock
  human-in: r3
  dirt(r1): 1
  dirt(r2): 0
  dirt(r3): 0
constraints:
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in=r)and(human-in=r)))"
  - name: the-dock-is-in-r2
    formula: "not (robot-in = dock and human-in = r2)"
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.5}
  - {name: docked, formula: "robot-in = dock", weight: 0.5}
require-agendas: completed
