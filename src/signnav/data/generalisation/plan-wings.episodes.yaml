format: signnav-episodes/1
map: "plan-wings"
episodes:
  - {start: [52,  100], goal: "34", command: "Navigate to room 34"}
  - {start: [52,  37], goal: "61", command: "Navigate to room 61"}
  - {start: [68,  162], goal: "5", command: "Navigate to room 5"}
  - {start: [52,  100], goal: "46", command: "Navigate to room 46"}
  - {start: [52,  162], goal: "29", command: "Find room 29"}
