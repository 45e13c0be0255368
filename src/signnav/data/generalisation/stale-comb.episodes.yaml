format: signnav-episodes/1
map: "stale-comb"
episodes:
  - {start: [198,  59], goal: "212", command: "Find room 212"}
  - {start: [41,  118], goal: "416", command: "Go to room 416"}
  - {start: [41,  38], goal: "406", command: "Take me to room 406"}
  - {start: [198,  59], goal: "129", command: "Navigate to room 129"}
  - {start: [161,  118], goal: "135", command: "Navigate to room 135"}
