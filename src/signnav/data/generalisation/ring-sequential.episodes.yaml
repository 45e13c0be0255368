format: signnav-episodes/1
map: "ring-sequential"
episodes:
  - {start: [14,  14], goal: "57", command: "Go to room 57"}
  - {start: [14,  134], goal: "4", command: "Go to room 4"}
  - {start: [74,  44], goal: "71", command: "Find room 71"}
  - {start: [14,  14], goal: "14", command: "Go to room 14"}
  - {start: [74,  134], goal: "31", command: "Find room 31"}
