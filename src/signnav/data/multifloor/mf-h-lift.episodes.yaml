format: signnav-episodes/1
map: "mf-h-lift"
episodes:
  - {start: [34,  45], goal: "146", command: "Go to room 146", floor: 1}
  - {start: [68,  13], goal: "313", command: "Navigate to room 313", floor: 2}
  - {start: [25,  77], goal: "211", command: "Find room 211", floor: 4}
  - {start: [34,  45], goal: "335", command: "Go to room 335", floor: 1}
  - {start: [68,  13], goal: "135", command: "Take me to room 135", floor: 1}
  - {start: [51,  14], goal: "201", command: "Navigate to room 201", floor: 3}
