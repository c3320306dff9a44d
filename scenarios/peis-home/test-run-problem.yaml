# The planning problem of the paper's test run ("A test run"; Cirillo, Karlsson & Saffiotti,
# ICAPS 2009): the PEIS-Home from 8 am to 1 pm, every room dirty from the beginning, and the SIX
# predefined morning agendas the recognizer chooses among (uniform prior). Minutes from 8:00.
# scenarios/peis-home/problem.yaml (the two agendas of Figure 8 alone) is kept as it was.
#
#   A1  Figure 8: sleep, bathe, breakfast, RELAX in the living room (the news, 60 min), cook, lunch
#   A2  Figure 8: the same morning, but RELAX is a film (watch-film, 100 min): A1 and A2 look
#       alike to every sensor (the couch, the TV) until A1's RELAX ends at minute 152
#   A3  no breakfast: sleep, bathe, straight to RELAX, cook, lunch        (parts at minute 60)
#   A4  sleeps in (two sleeps), then A1's morning without lunch           (parts at minute 31)
#   A5  reads in bed after sleeping, then bathes and cooks a brunch       (parts at minute 31)
#   A6  up at once: dresses at the wardrobe, showers, then A1's morning   (parts at minute 11)
#
# Why the agendas part where they do. What the robot sees is what the recognizer delivers: its
# place tracking reports every room change (go observes human-in = to) and the TV's power meter the
# end of RELAX (relax and watch-film observe tv-on = false; tv-on itself is never set: the planner
# does not model the TV, the literal only names the reading). The robot starts on the dock in the
# hall, and the hall joins every room, so no agenda may walk the human through the hall before the
# robot has got out of it (a shower at minute 2 would leave no safe move: that agenda alone is
# unsolvable), and no two agendas may part in the hall into the two rooms the robot could hide in
# (breakfast before the bath, kitchen vs bathroom at minute 33, made the six-agenda problem worth
# 0.33: a robot hiding in the kitchen is caught either way). The four others therefore part
# EARLIER than A1/A2 by staying put (A4, A5), by a walk seen early (A6 at 11) or by a different
# room after the bath (A3 at 60), each where a safe room is left (the kitchen before 33, the
# bedroom at 59-60). Measured (build/cohabit plan, 2 shared cores): six agendas value 1.000 cost
# 21.67, 251k belief situations, 1.5 s; A1+A2 only 1.000 (cost 22, 92k, 0.5 s); each alone 1.000.
#
# Dirt the activities leave: bathe the bathroom, breakfast and cook the kitchen, RELAX the living
# room (crumbs on the couch), so the living room can only be cleaned once RELAX is over. The
# kitchen is not a goal: the human cooks and lunches there until 1 pm, after any cleaning.
#
# The RELAX branch (Figure 8's a and b). Planned with A1 and A2, the robot cleans the bedroom
# while she bathes and waits there through RELAX (the bedroom is reached only through the living
# room). At minute 150-152 the policy branches on the end of RELAX:
#   b  [tv-on = false] (the news is over, A1): she walks to the kitchen to cook, and the robot
#      goes straight into the living room (robot-move(livingroom) at 152), cleans it, the
#      bathroom and the hall, and docks by minute 212;
#   a  [] (the film goes on, A2): the living room stays hers until 192, and the robot waits
#      (robot-wait) before doing the same.
# `cohabit plan` on this file with only A1 and A2 prints it; tests/scenarios/test_run_test.cpp
# runs both agendas end to end and checks that the two branches' next actions differ.
#
problem: peis-test-run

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
    duration: 60
    effects: ["dirt(livingroom) := dirt(livingroom) + 1"]
    observe: ["tv-on = false"]
  - action: watch-film
    duration: 100
    effects: ["dirt(livingroom) := dirt(livingroom) + 1"]
    observe: ["tv-on = false"]
  - {action: read, duration: 98}
  - {action: cook, duration: 60, effects: ["dirt(kitchen) := dirt(kitchen) + 1"]}
  - {action: lunch, duration: 46}

agendas:
  - name: A1
    probability: 0.16666667
    actions: [sleep, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), relax, go(hall), go(kitchen), cook, lunch]
  - name: A2
    probability: 0.16666667
    actions: [sleep, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), watch-film, go(hall), go(kitchen), cook, lunch]
  - name: A3
    probability: 0.16666667
    actions: [sleep, go(livingroom), go(hall), go(bathroom), bathe,
              go(hall), go(livingroom), relax, go(hall), go(kitchen), cook, lunch]
  - name: A4
    probability: 0.16666667
    actions: [sleep, sleep, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), relax, go(hall), go(kitchen), cook]
  - name: A5
    probability: 0.16666667
    actions: [sleep, read, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), cook, lunch]
  - name: A6
    probability: 0.16666665
    actions: [dress, go(livingroom), go(hall), go(bathroom), bathe, go(hall), go(kitchen), breakfast,
              go(hall), go(livingroom), relax, go(hall), go(kitchen), cook, lunch]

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
