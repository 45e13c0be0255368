format: signnav-episodes/1
map: "willow"
episodes:
  - {start: [121,  75], goal: "133", command: "Go to room 133"}
  - {start: [59,  20], goal: "105", command: "Go to room 105"}
  - {start: [101,  64], goal: "137", command: "Take me to room 137"}
  - {start: [121,  75], goal: "149", command: "Find room 149"}
  - {start: [94,  12], goal: "139", command: "Go to room 139"}
  - {start: [99,  77], goal: "127", command: "Find room 127"}
  - {start: [121,  75], goal: "142", command: "Go to room 142"}
  - {start: [55,  53], goal: "103", command: "Take me to room 103"}
  - {start: [103,  42], goal: "104", command: "Navigate to room 104"}
  - {start: [121,  75], goal: "130", command: "Find room 130"}
