format: signnav-episodes/1
map: "plan-wings"
episodes:
  - {start: [52,  100], goal: "16", command: "Navigate to room 16"}
  - {start: [52,  100], goal: "3", command: "Navigate to room 3"}
  - {start: [56,  100], goal: "25", command: "Navigate to room 25"}
  - {start: [52,  100], goal: "20", command: "Navigate to room 20"}
  - {start: [5,  100], goal: "21", command: "Find room 21"}
