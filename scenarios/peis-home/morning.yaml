# The paper's test run in the PEIS-Home: a morning from 8 am to 1 pm. The human follows agenda A1
# of Figure 8 (relaxes in the living room); the planner also considers A2 (reads in the bedroom)
# and branches on the observed end of RELAX. Every room is dirty from the beginning.
#
#   cohabit run scenarios/peis-home/morning.yaml --out /tmp/morning
scenario: peis-morning
home: ../homes/peis-home.yaml
problem: problem.yaml
seed: 1

human:
  agenda: A1
  durations: exact
  activities:
    sleep: {place: bed}
    go(livingroom): {place: livingroom}
    go(hall): {place: hall}
    go(bathroom): {place: bathroom}
    go(kitchen): {place: kitchen}
    go(bedroom): {place: bedroom}
    bathe: {place: sink, dirt: 1}
    breakfast: {place: kitchen-table, dirt: 1}
    relax: {place: couch, appliance: tv}
    read: {place: bed}
    cook: {place: stove, dirt: 1, appliance: stove}
    lunch: {place: kitchen-table}

# The PEIS-Home's sensors (docs/simulator.md, "Sensors"): a PIR per room, mats under the bed, the
# couch and a kitchen chair, contacts on the fridge, the wardrobe and every door, and the power of
# the TV and the stove. `noise: 0` gives perfect sensors; `model:` sets each kind's noise at
# noise 1 (the defaults are written out here).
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

# The robot learns what the human does from the sensors above (docs/recognition.md): layer-1
# rules turn readings into instantaneous actions, an activity HMM learned from labelled simulated
# mornings (training-days per agenda, seeds of their own) and the agenda recognizer decide when an
# activity has ended; those detections are the observations the policy branches on.
# `--recognizer oracle` uses the simulated human's own activity ends instead.
recognizer:
  kind: hmm
  training-days: 4
  rules:
    - {action: watching-tv, all: [appliance-tv, mat-couch], place: livingroom}
    - {action: lying-in-bed, all: [mat-bed], place: bedroom}
    - {action: at-the-fridge, all: [contact-fridge], place: kitchen}
    - {action: cooking, all: [appliance-stove], place: kitchen}
    - {action: at-the-table, all: [not appliance-stove], place: kitchen}

# What `cohabit test` checks (docs/simulator.md, "Expectations and `cohabit test`"): Figure 8's
# morning ends clean whichever agenda the human follows, after the monitor's replan.
expect:
  - agenda: [A1, A2]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    constraint-violation-seconds: "== 0"
    contacts: "== 0"
    replans: ">= 1"
    activity-accuracy: ">= 0.9"      # measured 1.000
