# two-robots-under-way.yaml with v1 sent a minute too early: its move into r2 began at minute 9
# and ends at 11, when the resident has just walked into r2 from her tea (a human action ending at
# the same minute as a robot's comes first, D5-D6). Whatever v2 does meanwhile, the move ends in
# her room, which never-in-the-residents-room forbids, and a busy robot cannot stop: the start is a
# dead end and there is no policy. `cohabit plan` says so (exit 0: it is an answer, not an error),
# the JSON has "root": -1 with null value and cost, and `--explain` names the move's end.
#
#   cohabit plan scenarios/three-rooms/two-robots-under-way-early.yaml --explain
#
include: [two-robots.yaml]
problem: three-rooms-two-robots-under-way-early
robot-time: 10
robots-under-way:
  - {action: "robot-move(v1, r2)", start: 9, end: 11}
