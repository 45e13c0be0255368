format: signnav-episodes/1
map: "mf-u-both"
episodes:
  - {start: [63,  50], goal: "2104", command: "Navigate to room 2104", floor: 1}
  - {start: [63,  83], goal: "1202", command: "Find room 1202", floor: 2}
  - {start: [57,  16], goal: "1109", command: "Find room 1109", floor: 2}
  - {start: [63,  50], goal: "1315", command: "Go to room 1315", floor: 1}
  - {start: [63,  15], goal: "2316", command: "Go to room 2316", floor: 2}
  - {start: [64,  78], goal: "2204", command: "Go to room 2204", floor: 1}
