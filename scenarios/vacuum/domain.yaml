# The vacuum-cleaner domain of Cirillo, Karlsson & Saffiotti (ICAPS 2009), "The vacuum cleaner
# scenario": a robotic vacuum cleans every dirty room and returns to its docking station without
# ever being in the same room as the human. Problem files include this file and add the rooms,
# the human's actions and agendas, the initial state and the goals.
domain: vacuum

types:
  room: {}
  location: {includes: [room]}   # every room, plus the docking station (declared by problems)

functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..9

robot-actions:
  - action: "robot-move(to: location)"
    precondition: "not (robot-in = to)"
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  # As printed in the paper: precond room(r) and dirt(r) > 0, results dirt(r) := dirt(r) - 1,
  # cost 2, time 10. The robot cleans the room it is in.
  - action: "robot-clean(r: room)"
    precondition: "room(r) and dirt(r) > 0 and robot-in = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  # Every robot duration is an even number of minutes, so the robot's clock only takes even
  # values: half as many belief situations as with odd waits, at a two-minute granularity.
  - action: robot-wait
    duration: 2
    cost: 0
  - action: robot-wait-long
    duration: 10
    cost: 0

constraints:
  # The paper's interaction constraint, as printed.
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in=r)and(human-in=r)))"

search-control:
  # The paper's search-control rule. The print has one ']' too many; this is the bracketing the
  # prose describes: a transition where the robot is in a room with dirt d > 0 and, in the next
  # belief situation, the human is still not in the room and the dirt is unchanged, is pruned.
  - name: clean-whenever-possible
    formula: "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and [next ((dirt(r)=d) and (not (human-in=r)))]))"
  # Move only where there is work, or home: to a dirty room or to the docking station (a clean
  # room is never worth visiting; the dock is always free of the human, so hiding there loses
  # nothing).
  - name: move-only-to-dirt-or-dock
    formula: "always (forall l in location: ((robot-in != l) and next (robot-in = l)) implies (l = dock or dirt(l) > 0))"
