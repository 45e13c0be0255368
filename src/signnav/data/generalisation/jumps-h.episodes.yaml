format: signnav-episodes/1
map: "jumps-h"
episodes:
  - {start: [59,  70], goal: "129", command: "Find room 129"}
  - {start: [118,  113], goal: "182", command: "Go to room 182"}
  - {start: [24,  24], goal: "189", command: "Take me to room 189"}
  - {start: [59,  70], goal: "116", command: "Navigate to room 116"}
  - {start: [118,  25], goal: "159", command: "Navigate to room 159"}
