format: signnav-episodes/1
map: "willow-wings"
episodes:
  - {start: [121,  75], goal: "606", command: "Go to room 606"}
  - {start: [128,  71], goal: "3-508", command: "Navigate to room 3-508"}
  - {start: [56,  55], goal: "3-506", command: "Go to room 3-506"}
  - {start: [121,  75], goal: "404", command: "Find room 404"}
  - {start: [38,  71], goal: "3-301", command: "Take me to room 3-301"}
