format: signnav-episodes/1
map: "small-plaza"
episodes:
  - {start: [6,  3], goal: "8", command: "Take me to room 8"}
  - {start: [4,  3], goal: "7", command: "Go to room 7"}
  - {start: [8,  4], goal: "9", command: "Navigate to room 9"}
  - {start: [6,  3], goal: "10", command: "Go to room 10"}
  - {start: [4,  3], goal: "6", command: "Find room 6"}
  - {start: [7,  5], goal: "4", command: "Go to room 4"}
  - {start: [6,  3], goal: "3", command: "Take me to room 3"}
  - {start: [6,  3], goal: "5", command: "Take me to room 5"}
  - {start: [4,  4], goal: "12", command: "Take me to room 12"}
  - {start: [6,  3], goal: "2", command: "Go to room 2"}
