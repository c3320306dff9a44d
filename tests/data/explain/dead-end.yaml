# A four-room flat whose dock is a dead end (tests/planner/explain_test.cpp, issue 15): the dock
# opens only onto the hall, and the constraint the-dock-is-in-the-hall forbids the robot on the dock
# while the human is in the hall. The human starts in the kitchen; in agenda early she walks into
# the hall at minute 1; every robot action takes two minutes, so whatever the robot starts at
# minute 0 it is still on the dock when go(hall) ends. Value 0 (status optimal); without the constraint, value 1.
problem: dead-end-dock

types:
  room: {}
  location: {includes: [room]}

objects:
  room: [hall, kitchen, bedroom]
  location: [dock]

functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..9
  adjacent(location, location): bool

robot-actions:
  - action: "robot-move(to: location)"
    precondition: "adjacent(robot-in, to)"
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  - action: "robot-clean(r: room)"
    precondition: "dirt(r) > 0 and robot-in = r"
    duration: 4
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: robot-wait
    duration: 2
    cost: 0

human-actions:
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - {action: sleep, duration: 20}
  - {action: cook, duration: 20}

agendas:
  - name: early
    probability: 0.5
    actions: [go(hall), go(kitchen), cook]
  - name: late
    probability: 0.5
    actions: [sleep, go(hall), go(kitchen), cook]

initial-state:
  robot-in: dock
  human-in: kitchen
  dirt(bedroom): 1
  adjacent(dock, hall): true
  adjacent(hall, dock): true
  adjacent(hall, kitchen): true
  adjacent(kitchen, hall): true
  adjacent(hall, bedroom): true
  adjacent(bedroom, hall): true

constraints:
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in=r)and(human-in=r)))"
  - name: the-dock-is-in-the-hall
    formula: "not (robot-in = dock and human-in = hall)"

goals:
  - {name: bedroom-clean, formula: "dirt(bedroom) = 0", weight: 1}
