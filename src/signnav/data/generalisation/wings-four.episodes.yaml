format: signnav-episodes/1
map: "wings-four"
episodes:
  - {start: [228,  69], goal: "424", command: "Navigate to room 424"}
  - {start: [136,  69], goal: "508", command: "Navigate to room 508"}
  - {start: [136,  88], goal: "506", command: "Find room 506"}
  - {start: [228,  69], goal: "505", command: "Go to room 505"}
  - {start: [136,  69], goal: "7-313", command: "Navigate to room 7-313"}
