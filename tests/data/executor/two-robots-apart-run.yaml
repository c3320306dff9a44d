# tests/data/executor/two-robots-apart.yaml lived out with the layered recognizer, as
# scenarios/three-rooms/two-robots-recognized.yaml lives out the shipped problem: a test scenario
# (tests/executor/joint_controller_test.cpp), where a replan finds one robot busy.
scenario: three-rooms-two-robots-apart
home: ../../../scenarios/homes/three-rooms.yaml
problem: two-robots-apart.yaml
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
