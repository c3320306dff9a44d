# A goal whose sum can leave 32 bits (it was judged true once): exit 2 at the sum.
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
  - {name: g, weight: 1, formula: "dirt(kitchen) + 1000000000 + 1000000000 + 1000000000 < 0"}
