format: signnav-episodes/1
map: "restart-comb"
episodes:
  - {start: [198,  59], goal: "31", command: "Navigate to room 31"}
  - {start: [41,  59], goal: "116", command: "Navigate to room 116"}
  - {start: [161,  93], goal: "202", command: "Go to room 202"}
  - {start: [198,  59], goal: "17", command: "Find room 17"}
  - {start: [101,  118], goal: "307", command: "Take me to room 307"}
