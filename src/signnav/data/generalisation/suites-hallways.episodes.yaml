format: signnav-episodes/1
map: "suites-hallways"
episodes:
  - {start: [67,  61], goal: "636", command: "Go to room 636"}
  - {start: [21,  61], goal: "542", command: "Go to room 542"}
  - {start: [68,  15], goal: "639", command: "Find room 639"}
  - {start: [67,  61], goal: "502", command: "Go to room 502"}
  - {start: [21,  141], goal: "608", command: "Find room 608"}
