format: signnav-episodes/1
map: "willow-odd-even"
episodes:
  - {start: [121,  75], goal: "134", command: "Navigate to room 134"}
  - {start: [73,  15], goal: "127", command: "Take me to room 127"}
  - {start: [72,  32], goal: "125", command: "Go to room 125"}
  - {start: [121,  75], goal: "132", command: "Take me to room 132"}
  - {start: [52,  42], goal: "105", command: "Navigate to room 105"}
