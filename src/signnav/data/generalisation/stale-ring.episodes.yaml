format: signnav-episodes/1
map: "stale-ring"
episodes:
  - {start: [15,  15], goal: "178", command: "Navigate to room 178"}
  - {start: [15,  15], goal: "136", command: "Navigate to room 136"}
  - {start: [93,  164], goal: "132", command: "Go to room 132"}
  - {start: [15,  15], goal: "141", command: "Find room 141"}
  - {start: [93,  183], goal: "181", command: "Take me to room 181"}
