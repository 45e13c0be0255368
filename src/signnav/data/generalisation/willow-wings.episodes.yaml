format: signnav-episodes/1
map: "willow-wings"
episodes:
  - {start: [121,  75], goal: "614", command: "Go to room 614"}
  - {start: [128,  71], goal: "3-601", command: "Navigate to room 3-601"}
  - {start: [67,  35], goal: "3-607", command: "Go to room 3-607"}
  - {start: [121,  75], goal: "404", command: "Find room 404"}
  - {start: [48,  68], goal: "3-301", command: "Take me to room 3-301"}
