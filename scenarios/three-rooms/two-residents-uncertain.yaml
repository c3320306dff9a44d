# scenarios/three-rooms/two-residents.yaml with both residents' activities of uncertain duration
# (docs/planner.md D1, D2 and D5 together): tea, read, nap and long-nap each last a discretised
# normal around the fixed model's minutes with sigma 20 % of it, five equally likely points
# (tea {7, 9, 10, 11, 13}, read {15, 18, 20, 22, 25}, ...); the walks stay one minute. The robot
# does not see how long either has left: it learns from the walks it sees, and from those it does
# not see by a given minute, when Bob has finished reading and whether Alice is on her way to r1.
#
#   cohabit plan scenarios/three-rooms/two-residents-uncertain.yaml
#
problem: three-rooms-two-residents-uncertain
types:
  room: {}
  location: {includes: [room]}
  human: {}
objects:
  room: [r1, r2, r3]
  location: [dock]
  human: [alice, bob]
functions:
  robot-in: location
  human-in(human): location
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
  - action: "go(h: human, to: room)"
    duration: 1
    effects: ["human-in(h) := to"]
    observe: ["human-in(h) = to"]
  - action: read
    duration: {normal: 20, sigma: 4, points: 5}
  - action: nap
    duration: {normal: 10, sigma: 2, points: 5}
  - action: long-nap
    duration: {normal: 30, sigma: 6, points: 5}
agendas:
  - {name: A1, human: alice, probability: 0.6, actions: [tea, long-nap]}
  - {name: A2, human: alice, probability: 0.4, actions: [tea, "go(alice, r2)", read, "go(alice, r1)", nap, "go(alice, r3)"]}
  - {name: B1, human: bob, probability: 0.5, actions: [read, "go(bob, r2)", nap]}
  - {name: B2, human: bob, probability: 0.5, actions: [read, "go(bob, r3)", long-nap]}
initial-state:
  robot-in: dock
  human-in(alice): r3
  human-in(bob): r1
  dirt(r1): 1
  dirt(r2): 0
  dirt(r3): 0
constraints:
  - name: never-in-the-same-room
    formula: "forall h in human: forall r: (not((robot-in=r)and(human-in(h)=r)))"
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.5}
  - {name: docked, formula: "robot-in = dock", weight: 0.5}
require-agendas: completed
horizon: 90
