format: signnav-episodes/1
map: "corridor-medium"
episodes:
  - {start: [24,  80], goal: "6", command: "Navigate to room 6"}
  - {start: [24,  80], goal: "32", command: "Navigate to room 32"}
  - {start: [25,  70], goal: "35", command: "Go to room 35"}
  - {start: [24,  80], goal: "34", command: "Find room 34"}
  - {start: [24,  158], goal: "29", command: "Take me to room 29"}
