format: signnav-episodes/1
map: "suites-h"
episodes:
  - {start: [49,  70], goal: "100Q", command: "Find room 100Q"}
  - {start: [98,  113], goal: "200H", command: "Go to room 200H"}
  - {start: [21,  25], goal: "200L", command: "Take me to room 200L"}
  - {start: [49,  70], goal: "100H", command: "Navigate to room 100H"}
  - {start: [98,  25], goal: "117", command: "Navigate to room 117"}
