# The three-room afternoon with a sensor noise of 1e308: exit 2 at the noise.
scenario: three-rooms-afternoon
home: ../../../scenarios/homes/three-rooms.yaml
problem: ../../../scenarios/three-rooms/problem.yaml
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
  noise: 1e308
  motion: [r1, r2, r3]  # a PIR per room: pir-r1, pir-r2, pir-r3
  contact: [d12, d23]   # door contacts: contact-d12, contact-d23
