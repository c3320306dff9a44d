# The smallest problem worth planning: one belief, one robot action, one goal. bench_startup
# runs `cohabit plan` on it to measure what a process costs before it plans anything.
problem: one-action

functions:
  lamp-on: bool

robot-actions:
  - action: switch-on
    precondition: "not lamp-on"
    duration: 1
    cost: 1
    effects: ["lamp-on := true"]

horizon: 10

initial-state:
  lamp-on: false

goals:
  - name: light
    formula: "lamp-on"
    weight: 1
