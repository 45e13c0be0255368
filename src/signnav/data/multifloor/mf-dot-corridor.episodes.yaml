format: signnav-episodes/1
map: "mf-dot-corridor"
episodes:
  - {start: [19,  75], goal: "3.32", command: "Go to room 3.32", floor: 1}
  - {start: [19,  1], goal: "4.27", command: "Go to room 4.27", floor: 4}
  - {start: [20,  112], goal: "3.18", command: "Take me to room 3.18", floor: 2}
  - {start: [19,  75], goal: "2.10", command: "Navigate to room 2.10", floor: 1}
  - {start: [19,  148], goal: "3.16", command: "Take me to room 3.16", floor: 3}
  - {start: [19,  53], goal: "4.20", command: "Find room 4.20", floor: 1}
