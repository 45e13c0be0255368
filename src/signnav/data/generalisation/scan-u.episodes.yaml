format: signnav-episodes/1
map: "scan-u"
episodes:
  - {start: [113,  80], goal: "168", command: "Go to room 168"}
  - {start: [113,  22], goal: "147", command: "Go to room 147"}
  - {start: [113,  48], goal: "171", command: "Find room 171"}
  - {start: [113,  80], goal: "103", command: "Go to room 103"}
  - {start: [113,  22], goal: "157", command: "Find room 157"}
