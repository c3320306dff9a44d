# Two residents in the three-room home with one robot (docs/planner.md, "Semantics beyond the
# paper", D5). Bob reads in r1 and then walks to r2 or to r3 for a nap; Alice has tea in r3 and
# then either naps there or walks to r2 to read, to r1 for a nap and back to r3. Their agendas are
# independent (the initial belief is the product of the two: four combinations), each walk is
# seen (go observes human-in of the walker), and the robot may share a room with neither. It has
# to clean r1, which Bob occupies at first, and be docked when both are done: when it sees Alice
# walk to r2 at minute 11 it knows she will nap in r1 over minutes 32-42 and keeps out of her way;
# when she does not walk it cleans as soon as it sees Bob leave.
#
#   cohabit plan scenarios/three-rooms/two-residents.yaml
#
problem: three-rooms-two-residents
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
    duration: 10
  - action: "go(h: human, to: room)"
    duration: 1
    effects: ["human-in(h) := to"]
    observe: ["human-in(h) = to"]
  - action: read
    duration: 20
  - action: nap
    duration: 10
  - action: long-nap
    duration: 30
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
horizon: 70
