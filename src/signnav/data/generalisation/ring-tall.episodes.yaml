format: signnav-episodes/1
map: "ring-tall"
episodes:
  - {start: [15,  15], goal: "366", command: "Take me to room 366"}
  - {start: [183,  15], goal: "337", command: "Take me to room 337"}
  - {start: [185,  57], goal: "396", command: "Go to room 396"}
  - {start: [15,  15], goal: "346", command: "Find room 346"}
  - {start: [183,  103], goal: "327", command: "Find room 327"}
