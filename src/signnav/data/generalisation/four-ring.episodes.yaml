format: signnav-episodes/1
map: "four-ring"
episodes:
  - {start: [15,  15], goal: "1069", command: "Navigate to room 1069"}
  - {start: [15,  15], goal: "1033", command: "Navigate to room 1033"}
  - {start: [103,  119], goal: "1030", command: "Go to room 1030"}
  - {start: [15,  15], goal: "1037", command: "Find room 1037"}
  - {start: [103,  163], goal: "1073", command: "Take me to room 1073"}
