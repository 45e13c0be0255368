format: signnav-episodes/1
map: "sparse-comb"
episodes:
  - {start: [198,  59], goal: "214", command: "Find room 214"}
  - {start: [41,  118], goal: "419", command: "Go to room 419"}
  - {start: [41,  38], goal: "410", command: "Take me to room 410"}
  - {start: [198,  59], goal: "130", command: "Navigate to room 130"}
  - {start: [161,  118], goal: "137", command: "Navigate to room 137"}
