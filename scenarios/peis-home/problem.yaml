# The planning problem of the paper's test run ("A test run"): the PEIS-Home from 8 am to 1 pm,
# every room dirty from the beginning, and the two agendas of Figure 8 that the recognizer found
# possible: alike until breakfast, then the human either relaxes in the living room (A1) or reads
# in the bedroom (A2). The end of RELAX is observable (the TV goes off), so the policy branches on
# it. Minutes from 8:00.
#
# Unlike scenarios/vacuum/domain.yaml (whose moves jump between locations, as in the paper's
# benchmarks), this problem follows the home's doors (scenarios/homes/peis-home.yaml): the robot
# moves between rooms that share a door, the dock is a spot in the hall, and the human walks one
# room at a time, so that the planner's timeline is the physical one.
problem: peis-morning

types:
  room: {}
  location: {includes: [room]}

objects:
  room: [livingroom, bedroom, bathroom, hall, kitchen]
  location: [dock]

functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..9
  adjacent(location, location): bool   # static: which places share a door

robot-actions:
  - action: "robot-move(to: location)"
    precondition: "adjacent(robot-in, to)"
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  - action: "robot-clean(r: room)"
    precondition: "room(r) and dirt(r) > 0 and robot-in = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: robot-wait
    duration: 2
    cost: 0
  - action: robot-wait-long
    duration: 10
    cost: 0

human-actions:
  - {action: sleep, duration: 30}
  - {action: "go(to: room)", duration: 1, effects: ["human-in := to"]}
  - {action: bathe, duration: 25, effects: ["dirt(bathroom) := dirt(bathroom) + 1"]}
  - {action: breakfast, duration: 30, effects: ["dirt(kitchen) := dirt(kitchen) + 1"]}
  - action: relax
    duration: 100
    observe: ["human-in = livingroom"]
  - {action: read, duration: 98}
  - {action: cook, duration: 60, effects: ["dirt(kitchen) := dirt(kitchen) + 1"]}
  - {action: lunch, duration: 46}

agendas:
  - name: A1
    probability: 0.5
    actions: [sleep, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), relax, go(hall), go(kitchen), cook, lunch]
  - name: A2
    probability: 0.5
    actions: [sleep, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), go(bedroom), read, go(livingroom), go(hall), go(kitchen), cook, lunch]

initial-state:
  robot-in: dock
  human-in: bedroom
  dirt(livingroom): 1
  dirt(bedroom): 1
  dirt(bathroom): 1
  dirt(hall): 1
  dirt(kitchen): 1
  adjacent(dock, hall): true
  adjacent(hall, dock): true
  adjacent(hall, livingroom): true
  adjacent(livingroom, hall): true
  adjacent(hall, bathroom): true
  adjacent(bathroom, hall): true
  adjacent(hall, kitchen): true
  adjacent(kitchen, hall): true
  adjacent(livingroom, bedroom): true
  adjacent(bedroom, livingroom): true

constraints:
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in=r)and(human-in=r)))"
  - name: the-dock-is-in-the-hall
    formula: "not (robot-in = dock and human-in = hall)"

# The kitchen is not a goal: the human cooks and lunches there until 1 pm, after any cleaning.
goals:
  - {name: livingroom-clean, formula: "dirt(livingroom) = 0", weight: 0.2}
  - {name: bedroom-clean, formula: "dirt(bedroom) = 0", weight: 0.2}
  - {name: bathroom-clean, formula: "dirt(bathroom) = 0", weight: 0.2}
  - {name: hall-clean, formula: "dirt(hall) = 0", weight: 0.2}
  - {name: back-at-dock, formula: "robot-in = dock", weight: 0.2}

require-agendas: completed
