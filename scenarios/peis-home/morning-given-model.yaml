# The PEIS-Home morning of morning.yaml (8 am to 1 pm, agenda A1, A2 considered) with layer 2
# of the recognizer written out, as the paper gave its recognizer its models.
#
# Nothing is trained: every activity's emission row and stay are given below, so `cohabit run`
# reports 0 training days (docs/recognition.md, "Layer-2 parameters in a scenario"). Delete a
# row, or a stay, and that part is learned by counting from simulated mornings instead.
#
#   cohabit run scenarios/peis-home/morning-given-model.yaml --out /tmp/given
scenario: peis-morning-given-model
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
  rules:
    - {action: watching-tv, all: [appliance-tv, mat-couch], place: livingroom}
    - {action: lying-in-bed, all: [mat-bed], place: bedroom}
    - {action: at-the-fridge, all: [contact-fridge], place: kitchen}
    - {action: cooking, all: [appliance-stove], place: kitchen}
    - {action: at-the-table, all: [not appliance-stove], place: kitchen}
  # Layer 2, given: P(feature on in a minute) per activity; a feature a row does not list has
  # `otherwise`. Features: on:SENSOR (on at some moment of the minute), changed:SENSOR, room:ROOM
  # (layer 1's room), action:NAME (a rule above). `stay`: P(the same activity the next minute),
  # the rest spread evenly over the other activities; 1 - 1/duration for the planner's durations.
  model:
    initial: {sleep: 1}
    stay: {sleep: 0.97, go(livingroom): 0.3, go(hall): 0.3, go(bathroom): 0.3, go(kitchen): 0.3, go(bedroom): 0.3,
           bathe: 0.96, breakfast: 0.97, relax: 0.98, read: 0.99, cook: 0.98, lunch: 0.98}
    otherwise: 0.02
    emissions:
      sleep: {room:bedroom: 0.95, on:mat-bed: 0.95, action:lying-in-bed: 0.95, on:pir-bedroom: 0.1}
      read: {room:bedroom: 0.95, on:mat-bed: 0.95, action:lying-in-bed: 0.95, on:pir-bedroom: 0.3}
      go(livingroom): {room:livingroom: 0.8, on:pir-livingroom: 0.9, changed:pir-livingroom: 0.8, on:contact-living-door: 0.3,
                       on:contact-bedroom-door: 0.3}
      go(hall): {room:hall: 0.8, on:pir-hall: 0.9, changed:pir-hall: 0.8, on:contact-living-door: 0.3}
      go(bathroom): {room:bathroom: 0.8, on:pir-bathroom: 0.9, changed:pir-bathroom: 0.8, on:contact-bathroom-door: 0.5}
      go(kitchen): {room:kitchen: 0.8, on:pir-kitchen: 0.9, changed:pir-kitchen: 0.8, on:contact-kitchen-door: 0.5}
      go(bedroom): {room:bedroom: 0.8, on:pir-bedroom: 0.9, changed:pir-bedroom: 0.8, on:contact-bedroom-door: 0.5}
      bathe: {room:bathroom: 0.95, on:pir-bathroom: 0.7}
      breakfast: {room:kitchen: 0.95, on:mat-chair-1: 0.9, action:at-the-table: 0.9, on:pir-kitchen: 0.5}
      lunch: {room:kitchen: 0.95, on:mat-chair-1: 0.9, action:at-the-table: 0.9, on:pir-kitchen: 0.5}
      relax: {room:livingroom: 0.95, on:mat-couch: 0.95, on:appliance-tv: 0.95, action:watching-tv: 0.9}
      cook: {room:kitchen: 0.95, on:appliance-stove: 0.95, action:cooking: 0.95, on:pir-kitchen: 0.7}

# What `cohabit test` checks: the written model is enough for the morning to end as with the
# learned one, whichever agenda the human follows (measured: activity accuracy 1.000 from layer 3,
# 0.817 from layer 2 alone, which cannot tell sleep from read or breakfast from lunch).
expect:
  - agenda: [A1, A2]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    constraint-violation-seconds: "== 0"
    contacts: "== 0"
    activity-accuracy: ">= 0.9"
