format: signnav-episodes/1
map: "atrium-spurs"
episodes:
  - {start: [74,  74], goal: "405", command: "Navigate to room 405"}
  - {start: [41,  41], goal: "129", command: "Navigate to room 129"}
  - {start: [107,  93], goal: "145", command: "Go to room 145"}
  - {start: [74,  74], goal: "127", command: "Find room 127"}
  - {start: [1,  74], goal: "401", command: "Take me to room 401"}
