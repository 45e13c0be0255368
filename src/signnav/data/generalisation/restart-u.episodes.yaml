format: signnav-episodes/1
map: "restart-u"
episodes:
  - {start: [113,  80], goal: "74", command: "Take me to room 74"}
  - {start: [1,  137], goal: "218", command: "Take me to room 218"}
  - {start: [115,  107], goal: "83", command: "Go to room 83"}
  - {start: [113,  80], goal: "27", command: "Find room 27"}
  - {start: [113,  21], goal: "228", command: "Find room 228"}
