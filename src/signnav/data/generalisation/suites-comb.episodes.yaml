format: signnav-episodes/1
map: "suites-comb"
episodes:
  - {start: [198,  59], goal: "430I", command: "Navigate to room 430I"}
  - {start: [51,  59], goal: "312", command: "Navigate to room 312"}
  - {start: [123,  102], goal: "332", command: "Go to room 332"}
  - {start: [198,  59], goal: "335", command: "Find room 335"}
  - {start: [121,  118], goal: "420A", command: "Take me to room 420A"}
