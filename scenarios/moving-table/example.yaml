# An afternoon with the moving table: the human reads in the living room, then either watches TV
# (and asks for a drink when it starts) or takes a nap. The request is observable (the human
# presses a button), so the table need not guess.
include: domain.yaml
problem: moving-table-afternoon

objects:
  room: [kitchen, livingroom, bedroom]
  location: [dock]

human-actions:
  - action: read
    duration: 20
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
  - action: start-tv
    duration: 3
    effects: ["human-wants-drink := true", "request-time := time"]
    observe: ["human-wants-drink = true"]
  - action: watch-tv
    duration: 40
  - action: nap
    duration: 40

agendas:
  - name: tv
    probability: 0.5
    actions: [read, start-tv, watch-tv]
  - name: nap
    probability: 0.5
    actions: [read, go(bedroom), nap]

initial-state:
  robot-in: dock
  human-in: livingroom
  fridge-in: kitchen
  human-wants-drink: false
  robot-has-drink: false
  request-time: 0

goals:
  - name: docked
    formula: "robot-in = dock"
    weight: 1.0

require-agendas: completed
