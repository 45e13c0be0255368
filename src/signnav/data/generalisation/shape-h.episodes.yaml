format: signnav-episodes/1
map: "shape-h"
episodes:
  - {start: [59,  70], goal: "147", command: "Take me to room 147"}
  - {start: [118,  25], goal: "135", command: "Take me to room 135"}
  - {start: [115,  25], goal: "162", command: "Go to room 162"}
  - {start: [59,  70], goal: "121", command: "Find room 121"}
  - {start: [59,  113], goal: "112", command: "Find room 112"}
