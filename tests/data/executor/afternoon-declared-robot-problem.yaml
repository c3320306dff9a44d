# scenarios/three-rooms/problem.yaml with its one robot declared (D6): type robot, object rob,
# robot-in(robot) and every robot action naming the robot first. The one-robot model exactly, so
# a run of it is a run of scenarios/three-rooms/afternoon.yaml (tests/executor/episode_test.cpp,
# Episode.OneDeclaredRobotRunsAsTheImplicitOne).
problem: three-rooms-vacuum
types:
  robot: {}
  room: {}
  location: {includes: [room]}
objects:
  robot: [rob]
  room: [r1, r2, r3]
  location: [dock]
functions:
  robot-in(robot): location
  human-in: location
  dirt(room): int 0..9
robot-actions:
  - action: "robot-move(b: robot, to: location)"
    precondition: "not (robot-in(b) = to) and not (robot-in(b) = r1 and to = r3) and not (robot-in(b) = r3 and to = r1)"
    duration: 2
    cost: 1
    effects: ["robot-in(b) := to"]
  - action: "robot-clean(b: robot, r: room)"
    precondition: "dirt(r) > 0 and robot-in(b) = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: "robot-wait(b: robot)"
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
  robot-in(rob): dock
  human-in: r3
  dirt(r1): 1
  dirt(r2): 0
  dirt(r3): 0
constraints:
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in(rob)=r)and(human-in=r)))"
  - name: the-dock-is-in-r2
    formula: "not (robot-in(rob) = dock and human-in = r2)"
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.5}
  - {name: docked, formula: "robot-in(rob) = dock", weight: 0.5}
require-agendas: completed
