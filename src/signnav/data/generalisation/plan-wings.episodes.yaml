format: signnav-episodes/1
map: "plan-wings"
episodes:
  - {start: [60,  43], goal: "23", command: "Navigate to room 23"}
  - {start: [60,  114], goal: "59", command: "Navigate to room 59"}
  - {start: [77,  112], goal: "56", command: "Navigate to room 56"}
  - {start: [60,  43], goal: "32", command: "Navigate to room 32"}
  - {start: [60,  186], goal: "44", command: "Find room 44"}
