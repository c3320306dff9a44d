# An afternoon in the three-room home: r1 is dirty; the human has tea in r3, then reads in r2 and
# goes back to r3 for a nap (the planner's agenda A1; it also considers A2, a long nap in r3, and
# A3, a longer read). The robot cleans r1 while watching where the human goes and returns to its
# dock (in r2) only once the human has left r2.
#
#   cohabit run scenarios/three-rooms/afternoon.yaml --out /tmp/afternoon
scenario: three-rooms-afternoon
home: ../homes/three-rooms.yaml
problem: problem.yaml
seed: 7

human:
  agenda: A1            # what the human really does
  durations: exact      # or: normal (with sigma: 0.1), drawn from the scenario seed
  activities:           # where each planner human action happens in the home
    tea: {place: r3}
    go(r2): {place: r2}
    read: {place: r2}
    read-long: {place: r2}
    go(r3): {place: r3}
    nap: {place: r3}
    long-nap: {place: r3}

sensors:                # docs/simulator.md, "Sensors"
  noise: 0              # perfect sensors; the kinds' default noise at noise 1
  motion: [r1, r2, r3]  # a PIR per room: pir-r1, pir-r2, pir-r3
  contact: [d12, d23]   # door contacts: contact-d12, contact-d23

# What `cohabit test` checks (docs/simulator.md, "Expectations and `cohabit test`"): clean with
# every agenda, also with noisy sensors; the robot waits on the human's moves only in A1.
expect:
  - agenda: [A1, A2, A3]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    contacts: "== 0"
  - noise: 1                         # the kinds' default noise
    seed: [1, 2, 3]
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
  - agenda: A1
    branch-taken: go(r2)-complete    # she was seen entering r2 during the clean
  - agenda: A2
    branch-taken: nothing-observed
