format: signnav-episodes/1
map: "mf-block-t"
episodes:
  - {start: [78,  54], goal: "1E-310", command: "Go to room 1E-310", floor: 1}
  - {start: [51,  54], goal: "1C-106", command: "Navigate to room 1C-106", floor: 1}
  - {start: [13,  56], goal: "1A-201", command: "Go to room 1A-201", floor: 1}
  - {start: [78,  54], goal: "1A-316", command: "Take me to room 1A-316", floor: 1}
  - {start: [51,  1], goal: "1C-112", command: "Go to room 1C-112", floor: 1}
  - {start: [23,  98], goal: "1A-315", command: "Take me to room 1A-315", floor: 1}
