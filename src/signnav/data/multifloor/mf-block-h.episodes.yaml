format: signnav-episodes/1
map: "mf-block-h"
episodes:
  - {start: [34,  45], goal: "C4-7", command: "Go to room C4-7", floor: 1}
  - {start: [34,  75], goal: "C1-15", command: "Take me to room C1-15", floor: 3}
  - {start: [37,  13], goal: "C1-16", command: "Navigate to room C1-16", floor: 2}
  - {start: [34,  45], goal: "A1-16", command: "Find room A1-16", floor: 1}
  - {start: [1,  75], goal: "C1-12", command: "Take me to room C1-12", floor: 1}
  - {start: [66,  13], goal: "C4-5", command: "Find room C4-5", floor: 1}
