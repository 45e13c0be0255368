format: signnav-episodes/1
map: "willow-odd-even"
episodes:
  - {start: [125,  73], goal: "142", command: "Navigate to room 142"}
  - {start: [33,  55], goal: "131", command: "Take me to room 131"}
  - {start: [75,  48], goal: "123", command: "Go to room 123"}
  - {start: [125,  73], goal: "137", command: "Take me to room 137"}
  - {start: [101,  38], goal: "114", command: "Navigate to room 114"}
