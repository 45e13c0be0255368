format: signnav-episodes/1
map: "shape-t"
episodes:
  - {start: [108,  99], goal: "147", command: "Go to room 147"}
  - {start: [19,  99], goal: "108", command: "Go to room 108"}
  - {start: [48,  101], goal: "150", command: "Find room 150"}
  - {start: [108,  99], goal: "113", command: "Go to room 113"}
  - {start: [19,  99], goal: "132", command: "Find room 132"}
