format: signnav-episodes/1
map: "sparse-hallways"
episodes:
  - {start: [63,  91], goal: "336", command: "Go to room 336"}
  - {start: [17,  151], goal: "206", command: "Go to room 206"}
  - {start: [108,  88], goal: "408", command: "Find room 408"}
  - {start: [63,  91], goal: "103", command: "Go to room 103"}
  - {start: [63,  151], goal: "212", command: "Find room 212"}
