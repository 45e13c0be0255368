format: signnav-episodes/1
map: "sparse-l"
episodes:
  - {start: [41,  17], goal: "229", command: "Take me to room 229"}
  - {start: [41,  218], goal: "144", command: "Take me to room 144"}
  - {start: [83,  166], goal: "216", command: "Go to room 216"}
  - {start: [41,  17], goal: "210", command: "Find room 210"}
  - {start: [41,  191], goal: "128", command: "Find room 128"}
