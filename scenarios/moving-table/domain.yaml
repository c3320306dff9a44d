# The moving-table domain of Cirillo, Karlsson & Saffiotti (ICAPS 2009), "The moving table
# scenario": a table that brings drinks must be ready with one within ten minutes of the human's
# request, and be back at its docking station at the end. Problems add the rooms, where the fridge
# is, the human's actions (some raise a request: human-wants-drink := true, request-time := time)
# and the agendas.
domain: moving-table

types:
  room: {}
  location: {includes: [room]}

functions:
  robot-in: location
  human-in: location
  fridge-in: room               # static: where drinks are fetched
  human-wants-drink: bool
  robot-has-drink: bool
  request-time: int 0..100000   # when the pending request was raised

definitions:
  time-elapsed-since-request: "time - request-time"

robot-actions:
  - action: "robot-move(to: location)"
    precondition: "not (robot-in = to)"
    duration: 2
    cost: 2
    effects: ["robot-in := to"]
  - action: robot-stay
    duration: 5
    cost: 2
  # Sleeping lasts longer and costs less than staying.
  - action: robot-sleep
    duration: 15
    cost: 1
  - action: robot-get-drink
    precondition: "robot-in = fridge-in and not robot-has-drink"
    duration: 2
    cost: 1
    effects: ["robot-has-drink := true"]
  - action: robot-deliver
    precondition: "robot-has-drink and human-wants-drink and robot-in = human-in"
    duration: 1
    cost: 1
    effects: ["robot-has-drink := false", "human-wants-drink := false"]

constraints:
  # The paper's interaction constraint, as printed.
  - name: drink-within-ten-minutes
    formula: "always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))"

search-control:
  # The paper's example rule: move only to the docking station, or to the human's room when he
  # wants a drink (and the table has one), or to the fridge to fetch one.
  - name: purposeful-moves
    formula: "always (forall l in location: ((robot-in != l) and next (robot-in = l)) implies (l = dock or (l = human-in and human-wants-drink) or (l = fridge-in and not robot-has-drink)))"
