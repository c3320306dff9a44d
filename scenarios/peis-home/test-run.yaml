# The paper's test run in the PEIS-Home (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "A test run",
# Figure 8): a morning from 8 am to 1 pm, every room dirty from the beginning; the human follows A1
# (relaxes in the living room) of the six predefined agendas of test-run-problem.yaml, which the
# recognizer narrows, A2 (reads in the bedroom) staying possible until minute 93. `--agenda A2`
# runs the other one. The planner sees what the recognizer delivers: room changes (PIRs, layer 1's
# place tracking) and the end of RELAX (the TV's power meter; relax has `appliance: tv`).
#
#   cohabit run scenarios/peis-home/test-run.yaml --out /tmp/tr --no-frames [--agenda A2] [--recognizer oracle]
#
# Measured (seed 1, noise 0): hmm and oracle, A1 and A2: goals achieved, success degree 1.000,
# shared-room minutes 0.00, docked; hmm: 6 replans (the last ones plan A1 alone in three timing
# variants of the activity under way, and branch on when RELAX ends); oracle: no replans. See the
# problem file's header for why the A1/A2 branch is taken on the bedroom walk, not on RELAX.
# Places are items and rooms of scenarios/homes/peis-home.yaml; the dirt matches the planner's
# effects (bathe, breakfast, relax, cook).
scenario: peis-test-run
home: ../homes/peis-home.yaml
problem: test-run-problem.yaml
seed: 1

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
