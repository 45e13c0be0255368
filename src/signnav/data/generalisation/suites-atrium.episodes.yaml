format: signnav-episodes/1
map: "suites-atrium"
episodes:
  - {start: [64,  64], goal: "443", command: "Take me to room 443"}
  - {start: [1,  64], goal: "427", command: "Take me to room 427"}
  - {start: [121,  64], goal: "451", command: "Go to room 451"}
  - {start: [64,  64], goal: "425", command: "Find room 425"}
  - {start: [97,  97], goal: "415", command: "Find room 415"}
