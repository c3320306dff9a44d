# The paper's test run (Figure 8: agendas A1 and A2 of test-run-problem.yaml) with the activity
# the policy branches on made uncertain, as the paper's conclusion asks ("relax the constraint that
# limits us to actions of fixed duration"; docs/planner.md, "Semantics beyond the paper", D1-D2):
# RELAX (the news) lasts a discretised normal of mean 60 and sigma 6 minutes, the film one of mean
# 100 and sigma 10, five equally likely points each. Everything else is as in test-run-problem.yaml.
#
# What changes. With fixed durations the policy learns which agenda she follows at minute 152,
# when the news ends or does not. Now the news can end anywhere from minute 144 to 160 and the
# film from 179 to 205: the robot waits in the bedroom, the end of RELAX is observed
# ([tv-on = false], then her walk to the hall and the kitchen), and every branch times its way
# into the living room from what it saw and when. The belief situations hold up to ten
# situations that differ only in the drawn duration d (policy JSON writes it per situation).
#
#   cohabit plan scenarios/peis-home/test-run-uncertain.yaml          # value 1, about 2 s
#
# Every activity uncertain (sleep, bathe, breakfast, cook, lunch as well) does not plan within
# minutes with this search: docs/planner.md gives the measured growth.
#
problem: peis-test-run-uncertain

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
  tv-on: bool                          # never changes: names the TV meter's reading when RELAX ends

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
  - {action: dress, duration: 10}
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - {action: bathe, duration: 25, effects: ["dirt(bathroom) := dirt(bathroom) + 1"]}
  - {action: breakfast, duration: 30, effects: ["dirt(kitchen) := dirt(kitchen) + 1"]}
  - action: relax
    duration: {normal: 60, sigma: 6, points: 5}    # 52, 57, 60, 63, 68 minutes
    effects: ["dirt(livingroom) := dirt(livingroom) + 1"]
    observe: ["tv-on = false"]
  - action: watch-film
    duration: {normal: 100, sigma: 10, points: 5}  # 87, 95, 100, 105, 113
    effects: ["dirt(livingroom) := dirt(livingroom) + 1"]
    observe: ["tv-on = false"]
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
              go(hall), go(livingroom), watch-film, go(hall), go(kitchen), cook, lunch]

initial-state:
  robot-in: dock
  human-in: bedroom
  tv-on: false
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

goals:
  - {name: livingroom-clean, formula: "dirt(livingroom) = 0", weight: 0.2}
  - {name: bedroom-clean, formula: "dirt(bedroom) = 0", weight: 0.2}
  - {name: bathroom-clean, formula: "dirt(bathroom) = 0", weight: 0.2}
  - {name: hall-clean, formula: "dirt(hall) = 0", weight: 0.2}
  - {name: back-at-dock, formula: "robot-in = dock", weight: 0.2}

require-agendas: completed
