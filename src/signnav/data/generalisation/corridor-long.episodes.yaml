format: signnav-episodes/1
map: "corridor-long"
episodes:
  - {start: [19,  120], goal: "115", command: "Find room 115"}
  - {start: [19,  1], goal: "156", command: "Go to room 156"}
  - {start: [18,  138], goal: "152", command: "Take me to room 152"}
  - {start: [19,  120], goal: "108", command: "Navigate to room 108"}
  - {start: [19,  238], goal: "120", command: "Navigate to room 120"}
