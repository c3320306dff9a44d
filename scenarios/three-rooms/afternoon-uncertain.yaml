# The afternoon of afternoon.yaml with every activity's duration uncertain: the planner's problem
# is uncertain.yaml (tea, read, read-long, nap and long-nap each a 5-point normal, sigma 20 %), and
# the simulated human lives each activity as one of its points, drawn per run from the scenario
# seed (docs/simulator.md, "The human"). The policy branches on when she is seen to move, not on
# when she was planned to; the monitor replans with the recognizer's forecast of how long the
# activity under way has left (docs/planner.md, D2).
#
#   cohabit run scenarios/three-rooms/afternoon-uncertain.yaml --out /tmp/afternoon-u [--seed N]
scenario: three-rooms-afternoon-uncertain
home: ../homes/three-rooms.yaml
problem: uncertain.yaml
seed: 7

human:
  agenda: A1
  durations: exact      # each activity lasts the point drawn for it
  activities:
    tea: {place: r3}
    go(r2): {place: r2}
    read: {place: r2}
    read-long: {place: r2}
    go(r3): {place: r3}
    nap: {place: r3}
    long-nap: {place: r3}

sensors:
  noise: 0
  motion: [r1, r2, r3]
  contact: [d12, d23]

recognizer:             # the layered recognizer (trained on simulated days), not the oracle
  kind: hmm
  training-days: 4

# Clean with every agenda and whatever she draws, with perfect and with noisy sensors, never in
# her room.
expect:
  - agenda: [A1, A2, A3]
    seed: [1, 2, 3, 4, 5]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    contacts: "== 0"
  - noise: 1
    seed: [1, 2, 3]
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
