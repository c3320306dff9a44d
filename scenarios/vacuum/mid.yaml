# A mid-sized vacuum problem for the planner benchmark (bench/planner_bench.cpp): four rooms and
# the dock, three candidate agendas of four events each, two rooms dirty at the start and
# breakfast dirtying the kitchen. Moves are observable only some of the time, as in the paper's
# generated problems.
include: domain.yaml
problem: vacuum-mid

objects:
  room: [kitchen, livingroom, bedroom, bathroom]
  location: [dock]

human-actions:
  - action: breakfast
    duration: 20
    effects: ["dirt(kitchen) := dirt(kitchen) + 1"]
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: "walk(to: room)"
    duration: 1
    effects: ["human-in := to"]
  - action: shower
    duration: 15
  - action: relax
    duration: 40
  - action: nap
    duration: 30

agendas:
  - name: A1
    probability: 0.4
    actions: [breakfast, go(bathroom), shower, walk(livingroom), relax]
  - name: A2
    probability: 0.35
    actions: [breakfast, go(livingroom), relax, walk(bedroom), nap]
  - name: A3
    probability: 0.25
    actions: [breakfast, walk(bedroom), nap, go(livingroom), relax]

initial-state:
  robot-in: dock
  human-in: kitchen
  dirt(kitchen): 0
  dirt(livingroom): 1
  dirt(bedroom): 1
  dirt(bathroom): 0

goals:
  - {name: kitchen-clean, formula: "dirt(kitchen) = 0", weight: 0.25}
  - {name: living-room-clean, formula: "dirt(livingroom) = 0", weight: 0.25}
  - {name: bedroom-clean, formula: "dirt(bedroom) = 0", weight: 0.25}
  - {name: back-at-dock, formula: "robot-in = dock", weight: 0.25}

require-agendas: completed
