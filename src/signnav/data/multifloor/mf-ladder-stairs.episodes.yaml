format: signnav-episodes/1
map: "mf-ladder-stairs"
episodes:
  - {start: [43,  26], goal: "2225", command: "Go to room 2225", floor: 1}
  - {start: [15,  81], goal: "2217", command: "Find room 2217", floor: 2}
  - {start: [15,  91], goal: "2215", command: "Go to room 2215", floor: 3}
  - {start: [43,  26], goal: "1128", command: "Navigate to room 1128", floor: 1}
  - {start: [15,  81], goal: "2208", command: "Find room 2208", floor: 1}
  - {start: [15,  51], goal: "3203", command: "Navigate to room 3203", floor: 1}
