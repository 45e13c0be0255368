format: signnav-episodes/1
map: "ring-compact"
episodes:
  - {start: [11,  11], goal: "127", command: "Find room 127"}
  - {start: [47,  67], goal: "156", command: "Go to room 156"}
  - {start: [11,  30], goal: "149", command: "Take me to room 149"}
  - {start: [11,  11], goal: "116", command: "Navigate to room 116"}
  - {start: [47,  67], goal: "115", command: "Navigate to room 115"}
