format: signnav-episodes/1
map: "four-h"
episodes:
  - {start: [63,  75], goal: "6027", command: "Find room 6027"}
  - {start: [130,  123], goal: "6111", command: "Go to room 6111"}
  - {start: [26,  122], goal: "6120", command: "Take me to room 6120"}
  - {start: [63,  75], goal: "6011", command: "Navigate to room 6011"}
  - {start: [130,  25], goal: "6069", command: "Navigate to room 6069"}
