format: signnav-episodes/1
map: "hallways-three"
episodes:
  - {start: [63,  151], goal: "316", command: "Take me to room 316"}
  - {start: [109,  31], goal: "218", command: "Take me to room 218"}
  - {start: [111,  112], goal: "410", command: "Go to room 410"}
  - {start: [63,  151], goal: "211", command: "Find room 211"}
  - {start: [63,  31], goal: "222", command: "Find room 222"}
