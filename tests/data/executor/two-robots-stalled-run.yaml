# scenarios/three-rooms/two-robots-recognized.yaml with v1's wheels stalled at minute 29 for 10
# minutes, in r2, just before it drives to the dock; in A1 she comes into r2 at minute 31 to
# watch tv. A test scenario (tests/executor/joint_failed_command_test.cpp): the retreat after a
# failed command with a robot in her way.
scenario: three-rooms-two-robots-stalled
home: ../../../scenarios/homes/three-rooms.yaml
problem: ../../../scenarios/three-rooms/two-robots-indoors.yaml
seed: 3

human:
  agenda: A1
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

recognizer:
  kind: hmm
  training-days: 4

faults:
  - {kind: stall-wheels, at: 28, minutes: 10}
