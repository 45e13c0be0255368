format: signnav-episodes/1
map: "stale-h"
episodes:
  - {start: [59,  70], goal: "321", command: "Go to room 321"}
  - {start: [59,  25], goal: "211", command: "Go to room 211"}
  - {start: [87,  25], goal: "323", command: "Find room 323"}
  - {start: [59,  70], goal: "102", command: "Go to room 102"}
  - {start: [59,  113], goal: "116", command: "Find room 116"}
