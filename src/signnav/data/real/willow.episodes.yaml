format: signnav-episodes/1
map: "willow"
episodes:
  - {start: [121,  75], goal: "121", command: "Go to room 121"}
  - {start: [55,  53], goal: "105", command: "Go to room 105"}
  - {start: [94,  95], goal: "123", command: "Take me to room 123"}
  - {start: [121,  75], goal: "136", command: "Find room 136"}
  - {start: [96,  12], goal: "134", command: "Go to room 134"}
  - {start: [92,  13], goal: "110", command: "Find room 110"}
  - {start: [121,  75], goal: "127", command: "Go to room 127"}
  - {start: [52,  121], goal: "103", command: "Take me to room 103"}
  - {start: [96,  68], goal: "112", command: "Navigate to room 112"}
  - {start: [121,  75], goal: "119", command: "Find room 119"}
