# The vacuum example with a horizon of 10^9 minutes: the robot may wait 5*10^8 times, so the search
# goes that deep. It took 4.5-5.9 GB once; now it ends on the memory budget (exit 3, its best policy).
include: ../../../scenarios/vacuum/domain.yaml
horizon: 1000000000
problem: vacuum-morning

objects:
  room: [kitchen, livingroom, bedroom]
  location: [dock]

human-actions:
  - action: breakfast
    duration: 15
    effects: ["dirt(kitchen) := dirt(kitchen) + 1"]
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: relax
    duration: 50
  - action: nap
    duration: 45

agendas:
  - name: A1
    probability: 0.6
    actions: [breakfast, go(livingroom), relax]
  - name: A2
    probability: 0.4
    actions: [breakfast, go(bedroom), nap, go(livingroom), relax]

initial-state:
  robot-in: dock
  human-in: kitchen
  dirt(kitchen): 0
  dirt(livingroom): 1
  dirt(bedroom): 1

goals:
  - name: kitchen-clean
    formula: "dirt(kitchen) = 0"
    weight: 0.3
  - name: living-room-clean
    formula: "dirt(livingroom) = 0"
    weight: 0.25
  - name: bedroom-clean
    formula: "dirt(bedroom) = 0"
    weight: 0.25
  - name: back-at-dock
    formula: "robot-in = dock"
    weight: 0.2

require-agendas: completed
