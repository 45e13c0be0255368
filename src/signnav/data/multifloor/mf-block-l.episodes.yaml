format: signnav-episodes/1
map: "mf-block-l"
episodes:
  - {start: [61,  13], goal: "2B-120", command: "Take me to room 2B-120", floor: 1}
  - {start: [61,  13], goal: "2A-212", command: "Navigate to room 2A-212", floor: 1}
  - {start: [63,  41], goal: "2A-102", command: "Navigate to room 2A-102", floor: 2}
  - {start: [61,  13], goal: "2B-121", command: "Go to room 2B-121", floor: 1}
  - {start: [61,  13], goal: "2B-102", command: "Take me to room 2B-102", floor: 2}
  - {start: [47,  13], goal: "2A-211", command: "Find room 2A-211", floor: 1}
