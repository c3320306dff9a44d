# A scenario with an expectation the robot misses, for `cohabit test` (tests/scenarios/cohabit_test.cmake):
# the three-rooms afternoon, where the human-aware robot shares no minute with the human, and the
# human-unaware one (the same planner without the interaction constraints) drives into her room.
# `cohabit test` must pass the first case, fail the second naming shared-room-minutes, and exit 5.
scenario: unaware-afternoon
home: ../../../scenarios/homes/three-rooms.yaml
problem: ../../../scenarios/three-rooms/problem.yaml
seed: 7

human:
  agenda: A1
  durations: exact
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

expect:
  - shared-room-minutes: "== 0"
  - controller: human-unaware
    shared-room-minutes: "== 0"
