format: signnav-episodes/1
map: "large-l-shape"
episodes:
  - {start: [41,  15], goal: "234", command: "Navigate to room 234"}
  - {start: [41,  242], goal: "4-108", command: "Go to room 4-108"}
  - {start: [48,  224], goal: "4-114", command: "Take me to room 4-114"}
  - {start: [41,  15], goal: "155", command: "Take me to room 155"}
  - {start: [77,  157], goal: "4-137", command: "Find room 4-137"}
  - {start: [32,  15], goal: "160", command: "Navigate to room 160"}
  - {start: [41,  15], goal: "4-157", command: "Go to room 4-157"}
  - {start: [41,  225], goal: "134", command: "Find room 134"}
  - {start: [43,  93], goal: "207", command: "Take me to room 207"}
  - {start: [41,  15], goal: "165", command: "Go to room 165"}
