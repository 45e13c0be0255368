format: signnav-episodes/1
map: "mf-block-ladder"
episodes:
  - {start: [43,  26], goal: "A4-15", command: "Find room A4-15", floor: 1}
  - {start: [15,  81], goal: "B5-10", command: "Go to room B5-10", floor: 4}
  - {start: [39,  81], goal: "A2-6", command: "Navigate to room A2-6", floor: 2}
  - {start: [43,  26], goal: "A4-20", command: "Go to room A4-20", floor: 1}
  - {start: [15,  26], goal: "A5-14", command: "Take me to room A5-14", floor: 1}
  - {start: [44,  57], goal: "A2-14", command: "Go to room A2-14", floor: 2}
