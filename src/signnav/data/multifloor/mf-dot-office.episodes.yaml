format: signnav-episodes/1
map: "mf-dot-office"
episodes:
  - {start: [34,  44], goal: "2.13", command: "Navigate to room 2.13", floor: 1}
  - {start: [34,  13], goal: "2.85", command: "Find room 2.85", floor: 1}
  - {start: [35,  19], goal: "1.19", command: "Take me to room 1.19", floor: 1}
  - {start: [34,  44], goal: "1.73", command: "Take me to room 1.73", floor: 1}
  - {start: [55,  44], goal: "1.37", command: "Go to room 1.37", floor: 2}
  - {start: [33,  57], goal: "1.58", command: "Take me to room 1.58", floor: 2}
