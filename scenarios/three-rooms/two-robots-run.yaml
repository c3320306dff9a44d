# Two vacuum cleaners living out the policy of two-robots.yaml in the three-room home (docs/planner.md
# D6; docs/executor.md, "Several robots"): she has tea in r1, crosses r2 and naps in r3 (agenda
# A2). Both robots start in their bays at the dock in r2; the planner does not know which agenda she
# follows until it sees her enter r3, and then v1, the cheaper, cleans r1 and r2 alone while v2
# stays docked.
#
#   cohabit run scenarios/three-rooms/two-robots-run.yaml --out /tmp/two-robots
scenario: three-rooms-two-robots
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

# What `cohabit test` checks: with either agenda both robots clean and dock, no constraint is
# broken (the dock lies in r2, so a docked robot "shares" r2 with her when she crosses it), and
# the robots' costs add up to the plan's. With the HMM recognizer her moves are seen some
# minutes late: two-robots-recognized.yaml.
expect:
  - agenda: [A1, A2]
    outcome: success
    success-degree: ">= 0.999"
    constraint-violation-seconds: "== 0"
    contacts: "== 0"
    robot-cost: "== 11"
  - controller: [no-monitor, conformant, oracle]
    success-degree: ">= 0.999"
    constraint-violation-seconds: "== 0"
