format: signnav-episodes/1
map: "hallways-two"
episodes:
  - {start: [67,  41], goal: "239", command: "Go to room 239"}
  - {start: [21,  101], goal: "143", command: "Go to room 143"}
  - {start: [67,  180], goal: "225", command: "Find room 225"}
  - {start: [67,  41], goal: "104", command: "Go to room 104"}
  - {start: [21,  161], goal: "207", command: "Find room 207"}
