format: signnav-episodes/1
map: "shape-l"
episodes:
  - {start: [79,  17], goal: "139", command: "Navigate to room 139"}
  - {start: [79,  17], goal: "108", command: "Navigate to room 108"}
  - {start: [80,  100], goal: "112", command: "Go to room 112"}
  - {start: [79,  17], goal: "109", command: "Find room 109"}
  - {start: [79,  128], goal: "125", command: "Take me to room 125"}
