format: signnav-episodes/1
map: "hospital-aws"
episodes:
  - {start: [31,  41], goal: "113", command: "Take me to room 113"}
  - {start: [122,  12], goal: "112", command: "Navigate to room 112"}
  - {start: [20,  47], goal: "115", command: "Find room 115"}
  - {start: [31,  41], goal: "110", command: "Navigate to room 110"}
  - {start: [142,  14], goal: "106", command: "Find room 106"}
  - {start: [89,  72], goal: "103", command: "Navigate to room 103"}
  - {start: [31,  41], goal: "114", command: "Navigate to room 114"}
  - {start: [137,  31], goal: "108", command: "Take me to room 108"}
  - {start: [41,  69], goal: "102", command: "Take me to room 102"}
  - {start: [31,  41], goal: "109", command: "Take me to room 109"}
