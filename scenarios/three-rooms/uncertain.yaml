# scenarios/three-rooms/problem.yaml with EVERY human activity's duration uncertain
# (docs/planner.md, "Semantics beyond the paper", D1-D2): tea, read, read-long, nap and long-nap
# each last a discretised normal around the fixed model's minutes with sigma 20 % of it, five
# equally likely points (tea {7, 9, 10, 11, 13}; read {15, 18, 20, 22, 25}; ...); her walks stay
# one minute. The robot sees every room change (go observes human-in), so the policy branches on
# when tea ends and she walks to r2 as well as on which agenda she follows, and times its visit
# to r1 from what it saw.
#
#   cohabit plan scenarios/three-rooms/uncertain.yaml      # value 1, cost 4, under 0.1 s
#
problem: three-rooms-vacuum-uncertain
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
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  - action: "robot-clean(r: room)"
    precondition: "dirt(r) > 0 and robot-in = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: robot-wait
    duration: 2
    cost: 0
human-actions:
  - action: tea
    duration: {normal: 10, sigma: 2, points: 5}
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: read
    duration: {normal: 20, sigma: 4, points: 5}
  - action: read-long
    duration: {normal: 24, sigma: 4.8, points: 5}
  - action: nap
    duration: {normal: 10, sigma: 2, points: 5}
  - action: long-nap
    duration: {normal: 30, sigma: 6, points: 5}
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
