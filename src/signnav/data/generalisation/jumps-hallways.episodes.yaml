format: signnav-episodes/1
map: "jumps-hallways"
episodes:
  - {start: [67,  41], goal: "333", command: "Go to room 333"}
  - {start: [21,  41], goal: "138", command: "Go to room 138"}
  - {start: [68,  15], goal: "335", command: "Find room 335"}
  - {start: [67,  41], goal: "104", command: "Go to room 104"}
  - {start: [21,  161], goal: "303", command: "Find room 303"}
