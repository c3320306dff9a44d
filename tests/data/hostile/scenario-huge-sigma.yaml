# The three-room afternoon with activity durations spread by a sigma of 1e300: exit 2 at the sigma.
scenario: three-rooms-afternoon
home: ../../../scenarios/homes/three-rooms.yaml
problem: ../../../scenarios/three-rooms/problem.yaml
seed: 7

human:
  agenda: A1            # what the human really does
  durations: normal
  sigma: 1e300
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
