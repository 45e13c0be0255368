format: signnav-episodes/1
map: "wings-tee"
episodes:
  - {start: [115,  109], goal: "312", command: "Go to room 312"}
  - {start: [41,  109], goal: "2-316", command: "Go to room 2-316"}
  - {start: [32,  109], goal: "211", command: "Navigate to room 211"}
  - {start: [115,  109], goal: "2-203", command: "Go to room 2-203"}
  - {start: [115,  109], goal: "114", command: "Take me to room 114"}
