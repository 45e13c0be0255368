format: signnav-episodes/1
map: "small-hallways"
episodes:
  - {start: [5,  1], goal: "106", command: "Navigate to room 106"}
  - {start: [5,  9], goal: "110", command: "Go to room 110"}
  - {start: [1,  6], goal: "108", command: "Go to room 108"}
  - {start: [5,  1], goal: "112", command: "Navigate to room 112"}
  - {start: [5,  9], goal: "102", command: "Take me to room 102"}
  - {start: [5,  1], goal: "113", command: "Go to room 113"}
  - {start: [5,  1], goal: "101", command: "Take me to room 101"}
  - {start: [1,  9], goal: "114", command: "Take me to room 114"}
  - {start: [1,  1], goal: "105", command: "Find room 105"}
  - {start: [5,  1], goal: "103", command: "Navigate to room 103"}
