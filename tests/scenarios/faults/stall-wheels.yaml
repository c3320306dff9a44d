# The PEIS morning with the robot's wheels stalled from minute 35 for 4 minutes: its drive from the
# hall into the living room (34-36) stops on the way.
scenario: fault-stall-wheels
home: ../../../scenarios/homes/peis-home.yaml
problem: ../../../scenarios/peis-home/problem.yaml
seed: 1
human:
  agenda: A1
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
    cook: {place: stove, dirt: 1, appliance: stove}
    lunch: {place: kitchen-table}
sensors:
  motion: [livingroom, bedroom, bathroom, kitchen, hall]
  pressure: [bed, couch, chair-1]
  contact: [fridge, wardrobe, bedroom-door, living-door, bathroom-door, kitchen-door]
  appliance: [tv, stove]
recognizer:
  kind: hmm
  rules:
    - {action: watching-tv, all: [appliance-tv, mat-couch], place: livingroom}
    - {action: lying-in-bed, all: [mat-bed], place: bedroom}
    - {action: at-the-fridge, all: [contact-fridge], place: kitchen}
    - {action: cooking, all: [appliance-stove], place: kitchen}
    - {action: at-the-table, all: [not appliance-stove], place: kitchen}
faults:
  - {kind: stall-wheels, at: 35, minutes: 4}
