format: signnav-episodes/1
map: "mf-dot-u"
episodes:
  - {start: [63,  50], goal: "1.48", command: "Go to room 1.48", floor: 0}
  - {start: [63,  83], goal: "2.34", command: "Navigate to room 2.34", floor: 0}
  - {start: [65,  48], goal: "3.46", command: "Find room 3.46", floor: 1}
  - {start: [63,  50], goal: "0.12", command: "Go to room 0.12", floor: 0}
  - {start: [63,  83], goal: "4.26", command: "Take me to room 4.26", floor: 4}
  - {start: [46,  84], goal: "3.16", command: "Navigate to room 3.16", floor: 0}
