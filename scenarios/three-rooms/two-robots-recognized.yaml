# two-robots-run.yaml with the robots steered by the layered recognizer (trained on simulated
# days) instead of the simulated human's own activity ends: her moves to r2 and r3 are reported
# about two minutes after them, so the robots wait for the reports where the policy branches on
# them, fall behind the plan's minutes, and catch up in the waits and move paddings that follow
# (docs/executor.md, "Several robots"). A sweep over duration spreads shows what the guard does
# when she runs early or late:
#
#   cohabit run scenarios/three-rooms/two-robots-recognized.yaml --agenda A1 --out /tmp/recognized
#   cohabit sweep scenarios/three-rooms/two-robots-recognized.yaml --agendas A1,A2 --sigma 0,0.2 \
#     --controllers human-aware,no-monitor,oracle --out /tmp/recognized-sweep
scenario: three-rooms-two-robots-recognized
home: ../homes/three-rooms.yaml
problem: two-robots-indoors.yaml
seed: 3

human:
  agenda: A2
  durations: exact
  activities:
    tea: {place: r1}
    go(r2): {place: r2}
    go(r3): {place: r3}
    read: {place: r3}
    tv: {place: r2}
    nap: {place: r3}

sensors:
  noise: 0
  motion: [r1, r2, r3]
  contact: [d12, d23]

recognizer:             # the layered recognizer (trained on simulated days): her moves are seen late
  kind: hmm
  training-days: 4

# What `cohabit test` checks: with the recognizer's late reports, noisy sensors or not, both
# robots clean and dock and no constraint is broken. They wait for her moves to be reported at
# the branches, are late for the plan by up to 5 minutes, and catch up in their waits
# (docs/executor.md, "Several robots").
expect:
  - agenda: [A1, A2]
    noise: [0, 1]
    seed: [1, 2, 3, 4, 5]
    outcome: success
    success-degree: ">= 0.999"
    constraint-violation-seconds: "== 0"
    contacts: "== 0"
    robot-cost: "== 11"
