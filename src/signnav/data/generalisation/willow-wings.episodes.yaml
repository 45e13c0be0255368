format: signnav-episodes/1
map: "willow-wings"
episodes:
  - {start: [121,  75], goal: "414", command: "Go to room 414"}
  - {start: [7,  42], goal: "3-303", command: "Navigate to room 3-303"}
  - {start: [52,  98], goal: "3-211", command: "Go to room 3-211"}
  - {start: [121,  75], goal: "205", command: "Find room 205"}
  - {start: [43,  27], goal: "3-207", command: "Take me to room 3-207"}
