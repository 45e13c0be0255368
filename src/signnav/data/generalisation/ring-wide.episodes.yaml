format: signnav-episodes/1
map: "ring-wide"
episodes:
  - {start: [15,  15], goal: "292", command: "Navigate to room 292"}
  - {start: [15,  15], goal: "223", command: "Navigate to room 223"}
  - {start: [93,  164], goal: "235", command: "Go to room 235"}
  - {start: [15,  15], goal: "254", command: "Find room 254"}
  - {start: [93,  183], goal: "260", command: "Take me to room 260"}
