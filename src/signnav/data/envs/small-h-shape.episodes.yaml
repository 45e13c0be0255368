format: signnav-episodes/1
map: "small-h-shape"
episodes:
  - {start: [5,  3], goal: "10", command: "Go to room 10"}
  - {start: [9,  1], goal: "15", command: "Find room 15"}
  - {start: [5,  5], goal: "5", command: "Go to room 5"}
  - {start: [5,  3], goal: "14", command: "Go to room 14"}
  - {start: [5,  1], goal: "9", command: "Find room 9"}
  - {start: [1,  5], goal: "3", command: "Go to room 3"}
  - {start: [5,  3], goal: "2", command: "Take me to room 2"}
  - {start: [1,  5], goal: "6", command: "Take me to room 6"}
  - {start: [4,  5], goal: "1", command: "Find room 1"}
  - {start: [5,  3], goal: "11", command: "Find room 11"}
