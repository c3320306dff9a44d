# scenarios/three-rooms/two-robots-recognized.yaml with the door between r1 and r2 blocked from
# minute 25 for 20 minutes: v1, done cleaning r1, cannot drive back through it (a drive blocked
# three times fails). A test scenario (tests/executor/joint_failed_command_test.cpp): what the
# several-robot controller does when a command fails.
scenario: three-rooms-two-robots-blocked
home: ../../../scenarios/homes/three-rooms.yaml
problem: ../../../scenarios/three-rooms/two-robots-indoors.yaml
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

recognizer:
  kind: hmm
  training-days: 4

faults:
  - {kind: block-door, door: d12, at: 25, minutes: 20}
