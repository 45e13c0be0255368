format: signnav-episodes/1
map: "sparse-ring"
episodes:
  - {start: [15,  15], goal: "177", command: "Navigate to room 177"}
  - {start: [15,  15], goal: "135", command: "Navigate to room 135"}
  - {start: [93,  164], goal: "133", command: "Go to room 133"}
  - {start: [15,  15], goal: "140", command: "Find room 140"}
  - {start: [93,  183], goal: "181", command: "Take me to room 181"}
