# The two-vacuum home of two-robots.yaml, planned again at minute 11 while v1 is half-way through
# its move into r2 (docs/planner.md D6, "Robots under way at the start"): a problem file may say
# which robots are busy when the plan starts, as the monitor does when it replans between two
# decisions. `robots-under-way` lists each busy robot's grounded action (the acting robot is its
# first argument), the minute it began (at most robot-time) and the minute it ends (after
# robot-time; left out, start + the action's duration, which must then be fixed). Its cost was
# paid when it began and is not in the plan's.
#
# The resident's tea began at minute 0 (human-time), so at minute 11 she is crossing into r2 and
# v1 arrives there at minute 12 as she leaves it, as in the policy of two-robots.yaml, which sends
# v1 at minute 10. The plan from here does what that policy does from minute 10 on, v2 a minute
# later (idle from minute 11, it waits two minutes for what v1 sees on arrival): when she goes out
# both clean, when she naps v1 cleans both rooms and v2 stops. Value 1, cost 8.5 (the 9.5 of
# two-robots.yaml less the move already paid for).
#
#   cohabit plan scenarios/three-rooms/two-robots-under-way.yaml
#
# Setting out a minute earlier leaves no plan at all: two-robots-under-way-early.yaml.
include: [two-robots.yaml]
problem: three-rooms-two-robots-under-way
robot-time: 11
robots-under-way:
  - {action: "robot-move(v1, r2)", start: 10}   # ends at minute 12: a move lasts 2
