# An integer range beyond 64 bits (it printed as int 0..-1 once): exit 2 at the range.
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
  - {name: g, weight: 1, formula: "dirt(kitchen) = 0"}
functions:
  big: int -9223372036854775809..9223372036854775808
