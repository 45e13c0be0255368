format: signnav-episodes/1
map: "hospital-aws"
episodes:
  - {start: [31,  41], goal: "111", command: "Take me to room 111"}
  - {start: [51,  24], goal: "126", command: "Navigate to room 126"}
  - {start: [16,  35], goal: "130", command: "Find room 130"}
  - {start: [31,  41], goal: "107", command: "Navigate to room 107"}
  - {start: [98,  41], goal: "112", command: "Find room 112"}
  - {start: [74,  56], goal: "103", command: "Navigate to room 103"}
  - {start: [31,  41], goal: "124", command: "Navigate to room 124"}
  - {start: [153,  75], goal: "118", command: "Take me to room 118"}
  - {start: [34,  33], goal: "105", command: "Take me to room 105"}
  - {start: [31,  41], goal: "128", command: "Go to room 128"}
