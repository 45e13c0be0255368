format: signnav-episodes/1
map: "willow-wings"
episodes:
  - {start: [125,  73], goal: "402", command: "Go to room 402"}
  - {start: [99,  62], goal: "3-214", command: "Navigate to room 3-214"}
  - {start: [53,  104], goal: "3-303", command: "Go to room 3-303"}
  - {start: [125,  73], goal: "109", command: "Find room 109"}
  - {start: [95,  3], goal: "3-118", command: "Take me to room 3-118"}
