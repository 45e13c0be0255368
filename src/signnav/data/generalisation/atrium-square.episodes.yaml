format: signnav-episodes/1
map: "atrium-square"
episodes:
  - {start: [49,  49], goal: "121", command: "Find room 121"}
  - {start: [21,  77], goal: "145", command: "Go to room 145"}
  - {start: [22,  29], goal: "137", command: "Take me to room 137"}
  - {start: [49,  49], goal: "109", command: "Navigate to room 109"}
  - {start: [77,  77], goal: "113", command: "Navigate to room 113"}
