# A quantified integer over two billion values: exit 2 at the variable, before they are made.
include: ../../../scenarios/vacuum/domain.yaml
problem: hostile
horizon: 60
objects:
  room: [kitchen, bedroom]
  location: [dock]
human-actions:
  - {action: read, duration: "2"}
agendas:
  - {name: a, probability: 1, actions: [read]}
initial-state: {robot-in: dock, human-in: bedroom, dirt(kitchen): 1}
goals:
  - {name: g, weight: 1, formula: "exists v: (big = v and v > 5) or dirt(kitchen) = 0"}
functions:
  big: int -1000000000..1000000000
