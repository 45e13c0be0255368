format: signnav-episodes/1
map: "shape-u"
episodes:
  - {start: [113,  80], goal: "117", command: "Find room 117"}
  - {start: [1,  21], goal: "171", command: "Go to room 171"}
  - {start: [25,  137], goal: "140", command: "Take me to room 140"}
  - {start: [113,  80], goal: "109", command: "Navigate to room 109"}
  - {start: [1,  137], goal: "122", command: "Navigate to room 122"}
