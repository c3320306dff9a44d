# The paper's test run in the PEIS-Home: a morning from 8 am to 1 pm. The human follows agenda A1
# of Figure 8 (relaxes in the living room); the planner also considers A2 (reads in the bedroom)
# and branches on the observed end of RELAX. Every room is dirty from the beginning.
#
#   cohabit run scenarios/peis-home/morning.yaml --out /tmp/morning
scenario: peis-morning
home: ../homes/peis-home.yaml
problem: problem.yaml
seed: 1

human:
  agenda: A1
  durations: exact
  activities:
    sleep: {place: bed}
    go(livingroom): {place: livingroom}
    go(hall): {place: hall}
    go(bathroom): {place: bathroom}
    go(kitchen): {place: kitchen}
    go(bedroom): {place: bedroom}
    bathe: {place: sink, dirt: 1}
    breakfast: {place: kitchen-table, dirt: 1}
    relax: {place: couch, appliance: tv}
    read: {place: bed}
    cook: {place: stove, dirt: 1}
    lunch: {place: kitchen-table}
