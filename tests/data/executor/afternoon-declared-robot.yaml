# scenarios/three-rooms/afternoon.yaml on its problem with the robot declared
# (afternoon-declared-robot-problem.yaml): every run must be the implicit robot's run.
scenario: three-rooms-afternoon-declared-robot
home: ../../../scenarios/homes/three-rooms.yaml
problem: afternoon-declared-robot-problem.yaml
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
