format: signnav-episodes/1
map: "mf-office-tower"
episodes:
  - {start: [34,  44], goal: "605", command: "Take me to room 605", floor: 1}
  - {start: [13,  13], goal: "414", command: "Navigate to room 414", floor: 4}
  - {start: [37,  75], goal: "336", command: "Navigate to room 336", floor: 3}
  - {start: [34,  44], goal: "249", command: "Find room 249", floor: 1}
  - {start: [13,  13], goal: "134", command: "Navigate to room 134", floor: 5}
  - {start: [55,  41], goal: "436", command: "Navigate to room 436", floor: 3}
