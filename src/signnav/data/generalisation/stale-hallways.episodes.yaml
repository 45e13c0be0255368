format: signnav-episodes/1
map: "stale-hallways"
episodes:
  - {start: [63,  91], goal: "329", command: "Take me to room 329"}
  - {start: [109,  31], goal: "224", command: "Take me to room 224"}
  - {start: [111,  104], goal: "421", command: "Go to room 421"}
  - {start: [63,  91], goal: "235", command: "Find room 235"}
  - {start: [63,  151], goal: "205", command: "Find room 205"}
