format: signnav-episodes/1
map: "large-h-shape"
episodes:
  - {start: [65,  61], goal: "121", command: "Take me to room 121"}
  - {start: [65,  15], goal: "311", command: "Navigate to room 311"}
  - {start: [80,  106], goal: "116", command: "Go to room 116"}
  - {start: [65,  61], goal: "120", command: "Find room 120"}
  - {start: [1,  15], goal: "329", command: "Go to room 329"}
  - {start: [64,  95], goal: "327", command: "Go to room 327"}
  - {start: [65,  61], goal: "307", command: "Take me to room 307"}
  - {start: [1,  105], goal: "211", command: "Take me to room 211"}
  - {start: [35,  14], goal: "317", command: "Find room 317"}
  - {start: [65,  61], goal: "130", command: "Take me to room 130"}
