# The afternoon of afternoon.yaml with the robot's own durations uncertain: the planner's problem
# is robot-uncertain.yaml (a move takes 2 or 3 minutes, cleaning r1 7, 10 or 13), and in each run
# every robot action lasts a point drawn from its distribution on the run's "robot-durations"
# stream (docs/executor.md). The policy branches on when the robot's action ended as on what it
# observed, so a long clean leads to a later, different continuation, never into her room.
#
#   cohabit run scenarios/three-rooms/afternoon-robot-uncertain.yaml --out /tmp/afternoon-r [--seed N]
scenario: three-rooms-afternoon-robot-uncertain
home: ../homes/three-rooms.yaml
problem: robot-uncertain.yaml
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

# Clean and dock with every agenda and whatever the robot draws, with perfect and with noisy
# sensors, never in her room.
expect:
  - agenda: [A1, A2, A3]
    seed: [1, 2, 3, 4, 5, 6, 7, 8]
    outcome: success
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
    contacts: "== 0"
  - noise: 1
    seed: [1, 2, 3]
    success-degree: ">= 0.999"
    shared-room-minutes: "== 0"
