# The paper's test run in the PEIS-Home (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "A test run",
# Figure 8): a morning from 8 am to 1 pm, every room dirty from the beginning; the human follows A1
# (the news on the couch, 60 minutes) of the six predefined agendas of test-run-problem.yaml, which
# the recognizer narrows to A1 and A2 (a film on the couch, 100 minutes: the same to every sensor
# until the news ends). `--agenda A2` runs the other one. The planner sees what the recognizer
# delivers: room changes (PIRs, layer 1's place tracking) and the end of RELAX (the TV's power
# meter; relax and watch-film have `appliance: tv`).
#
#   cohabit run scenarios/peis-home/test-run.yaml --out /tmp/tr --no-frames [--agenda A2] [--recognizer oracle]
#
# Measured (seed 1, noise 0, default hmm recognizer): A1 and A2 both end "goals achieved, nothing
# shared with the human", success degree 1.000, docked, after 3 replans, the last at 09:00 with A1
# 0.50, A2 0.50; then at 10:34 A1 takes "branch b: relax, go(hall) observed complete ... ->
# robot-move(livingroom)" and A2 "branch a: nothing observed -> robot-wait" (see the problem
# file's header for the policy). Places are items and rooms of scenarios/homes/peis-home.yaml; the
# dirt matches the planner's effects (bathe, breakfast, relax, watch-film, cook).
scenario: peis-test-run
home: ../homes/peis-home.yaml
problem: test-run-problem.yaml
seed: 1
clock: "08:00"     # minute 0 is 8 am: the story of a run is told in times of day

human:
  agenda: A1
  durations: exact
  activities:
    sleep: {place: bed}
    dress: {place: wardrobe}
    go(livingroom): {place: livingroom}
    go(hall): {place: hall}
    go(bathroom): {place: bathroom}
    go(kitchen): {place: kitchen}
    go(bedroom): {place: bedroom}
    bathe: {place: sink, dirt: 1}
    breakfast: {place: kitchen-table, dirt: 1}
    relax: {place: couch, appliance: tv, dirt: 1}
    watch-film: {place: couch, appliance: tv, dirt: 1}
    read: {place: bed}
    cook: {place: stove, dirt: 1, appliance: stove}
    lunch: {place: kitchen-table}

sensors:
  noise: 0
  model:
    motion: {miss: 0.15, false-alarms-per-hour: 2, latency: 2s, period: 1s, still-fraction: 0.05}
    pressure: {miss: 0.05, false-alarms-per-hour: 0.5, latency: 1s, period: 1s}
    contact: {miss: 0.02, false-alarms-per-hour: 0.2, latency: 500ms, period: 1s, open: 20s}
    appliance: {miss: 0.01, false-alarms-per-hour: 0.1, latency: 3s, period: 2s}
  motion: [livingroom, bedroom, bathroom, kitchen, hall]          # pir-<room>
  pressure: [bed, couch, chair-1]                                  # mat-<item>
  contact: [fridge, wardrobe, bedroom-door, living-door, bathroom-door, kitchen-door]   # contact-<target>
  appliance: [tv, stove]                                           # appliance-<item>

recognizer:
  kind: hmm
  training-days: 4
  rules:
    - {action: watching-tv, all: [appliance-tv, mat-couch], place: livingroom}
    - {action: lying-in-bed, all: [mat-bed], place: bedroom}
    - {action: at-the-fridge, all: [contact-fridge], place: kitchen}
    - {action: cooking, all: [appliance-stove], place: kitchen}
    - {action: at-the-table, all: [not appliance-stove], place: kitchen}

# What `cohabit test` checks (docs/simulator.md, "Expectations and `cohabit test`"), as measured
# above: both agendas end clean after the monitor's replans; only A1's news is seen to end.
expect:
  - agenda: [A1, A2]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    constraint-violation-seconds: "== 0"
    replans: ">= 1"
    activity-accuracy: ">= 0.8"      # measured 0.865 (A1), 0.917 (A2)
  - agenda: A1
    branch-taken: relax-complete     # branch b: relax, go(hall) observed complete
  - agenda: A2
    branch-taken: "!= relax-complete"
