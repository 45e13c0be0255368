format: signnav-episodes/1
map: "willow"
episodes:
  - {start: [121,  75], goal: "132", command: "Go to room 132"}
  - {start: [52,  42], goal: "104", command: "Go to room 104"}
  - {start: [98,  68], goal: "136", command: "Take me to room 136"}
  - {start: [121,  75], goal: "145", command: "Find room 145"}
  - {start: [94,  12], goal: "125", command: "Go to room 125"}
  - {start: [96,  69], goal: "129", command: "Find room 129"}
  - {start: [121,  75], goal: "139", command: "Go to room 139"}
  - {start: [46,  34], goal: "103", command: "Take me to room 103"}
  - {start: [100,  37], goal: "105", command: "Navigate to room 105"}
  - {start: [121,  75], goal: "130", command: "Find room 130"}
