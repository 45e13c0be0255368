format: signnav-episodes/1
map: "atrium-wide"
episodes:
  - {start: [54,  109], goal: "31", command: "Go to room 31"}
  - {start: [23,  177], goal: "112", command: "Go to room 112"}
  - {start: [85,  83], goal: "5", command: "Find room 5"}
  - {start: [54,  109], goal: "10", command: "Go to room 10"}
  - {start: [85,  41], goal: "17", command: "Find room 17"}
