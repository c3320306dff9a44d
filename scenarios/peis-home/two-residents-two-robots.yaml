# Two residents and two robots in the PEIS-Home (docs/planner.md, "Semantics beyond the paper", D5
# and D6): a vacuum cleaner (vac) that must clean the hall and the bathroom, and a moving table
# (table) that must bring Bob a drink within ten minutes of his asking for one, as in the paper's
# two domains (scenarios/vacuum/, scenarios/moving-table/), planned jointly. The robots are the
# objects of type `robot`, here of its two subtypes `vacuum` and `moving-table`: each robot has its
# own actions, whose first parameter is the acting robot (a wait is written once, for any robot).
# Minutes from the start; the rooms and doors of scenarios/homes/peis-home.yaml (bedroom -
# livingroom - hall, and the bathroom and the kitchen off the hall), the robots' dock a niche off
# the hall that no resident enters.
#
# Alice sleeps in the bedroom for ten minutes, walks through the living room and the hall, and
# either bathes (AL1) or has breakfast in the kitchen (AL2). Bob reads in the living room for ten
# minutes and either turns the TV on and asks for a drink (B1: the request is seen) or walks
# through the hall to the kitchen to cook (B2). The agendas of the two are independent (four
# combinations); every walk is seen. The vacuum may share a room with neither resident nor with the
# table; the table may (it serves them), but must have Bob's drink to him within ten minutes.
#
# The table cannot fetch a drink from the kitchen and bring it within ten minutes of the request,
# so it fetches one first, before it knows whether Bob will want it, and waits with it in the
# hall: when Bob is seen to turn the TV on it serves him (at minute 16, asked at 12); when he is
# seen to walk to the kitchen it takes the drink back to the dock. The vacuum waits for Alice to
# cross the hall. When she is seen to go to the kitchen it cleans the bathroom and the hall and
# docks; when she bathes it cleans the hall, steps aside (into the kitchen, or the dock when Bob
# cooks there) while she walks back, and cleans the bathroom after her bath, too late to dock
# before the morning ends: the bathroom is worth more than the dock. Value 0.9 (1 when Alice
# has breakfast, 0.8 when she bathes).
#
#   cohabit plan scenarios/peis-home/two-residents-two-robots.yaml
#
problem: peis-two-residents-two-robots

types:
  room: {}
  location: {includes: [room]}
  human: {}
  vacuum: {}
  moving-table: {}
  robot: {includes: [vacuum, moving-table]}

objects:
  room: [livingroom, bedroom, bathroom, hall, kitchen]
  location: [dock]
  human: [alice, bob]
  vacuum: [vac]
  moving-table: [table]

functions:
  robot-in(robot): location
  human-in(human): location
  dirt(room): int 0..9
  has-drink(moving-table): bool
  wants-drink(human): bool
  request-time(human): int 0..1000     # when the pending request was raised
  adjacent(location, location): bool   # static: which places share a door

robot-actions:
  - action: "vacuum-move(v: vacuum, to: location)"
    precondition: "adjacent(robot-in(v), to)"
    duration: 2
    cost: 1
    effects: ["robot-in(v) := to"]
  - action: "vacuum-clean(v: vacuum, r: room)"
    precondition: "dirt(r) > 0 and robot-in(v) = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: "table-move(t: moving-table, to: location)"
    precondition: "adjacent(robot-in(t), to)"
    duration: 2
    cost: 2
    effects: ["robot-in(t) := to"]
  - action: "table-get-drink(t: moving-table)"
    precondition: "robot-in(t) = kitchen and not has-drink(t)"
    duration: 2
    cost: 1
    effects: ["has-drink(t) := true"]
  - action: "table-deliver(t: moving-table, h: human)"
    precondition: "has-drink(t) and wants-drink(h) and robot-in(t) = human-in(h)"
    duration: 2
    cost: 1
    effects: ["has-drink(t) := false", "wants-drink(h) := false"]
  - action: "robot-wait(r: robot)"
    duration: 2
    cost: 0

human-actions:
  - {action: sleep, duration: 10}
  - action: "go(h: human, to: room)"
    duration: 1
    effects: ["human-in(h) := to"]
    observe: ["human-in(h) = to"]
  - {action: bathe, duration: 15}
  - {action: breakfast, duration: 15}
  - {action: read, duration: 10}
  - action: start-tv
    duration: 2
    effects: ["wants-drink(bob) := true", "request-time(bob) := time"]
    observe: ["wants-drink(bob) = true"]
  - {action: watch-tv, duration: 30}
  - {action: cook, duration: 30}

agendas:
  - {name: AL1, human: alice, probability: 0.5,
     actions: [sleep, "go(alice, livingroom)", "go(alice, hall)", "go(alice, bathroom)", bathe,
              "go(alice, hall)", "go(alice, livingroom)"]}
  - {name: AL2, human: alice, probability: 0.5,
     actions: [sleep, "go(alice, livingroom)", "go(alice, hall)", "go(alice, kitchen)", breakfast]}
  - {name: B1, human: bob, probability: 0.5, actions: [read, start-tv, watch-tv]}
  - {name: B2, human: bob, probability: 0.5, actions: [read, "go(bob, hall)", "go(bob, kitchen)", cook]}

initial-state:
  robot-in(vac): dock
  robot-in(table): dock
  human-in(alice): bedroom
  human-in(bob): livingroom
  dirt(livingroom): 0
  dirt(bedroom): 0
  dirt(bathroom): 1
  dirt(hall): 1
  dirt(kitchen): 0
  has-drink(table): false
  wants-drink(alice): false
  wants-drink(bob): false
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
  - name: vacuum-away-from-the-residents
    formula: "forall v in vacuum: forall h in human: robot-in(v) != human-in(h)"
  - name: vacuum-and-table-apart
    formula: "forall v in vacuum: forall t in moving-table: robot-in(v) = robot-in(t) implies robot-in(v) = dock"
  - name: drink-within-ten-minutes
    formula: "forall h in human: always (not wants-drink(h) or time - request-time(h) <= 10)"

goals:
  - {name: hall-clean, formula: "dirt(hall) = 0", weight: 0.3}
  - {name: bathroom-clean, formula: "dirt(bathroom) = 0", weight: 0.3}
  - {name: vacuum-docked, formula: "robot-in(vac) = dock", weight: 0.2}
  - {name: table-docked, formula: "robot-in(table) = dock", weight: 0.2}

require-agendas: completed
