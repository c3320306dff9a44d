# A home whose room and door are 1e300 m large: exit 2 at each number.
rooms:
  - {name: r1, rect: [0, 0, 1e300, 4]}
dock: {at: [1, 1e5]}
doors: [{name: d, rooms: [r1, r1], at: [0, 0], width: 1e300}]
