format: signnav-episodes/1
map: "scan-ring"
episodes:
  - {start: [16,  16], goal: "680", command: "Navigate to room 680"}
  - {start: [93,  16], goal: "664", command: "Navigate to room 664"}
  - {start: [81,  17], goal: "665", command: "Find room 665"}
  - {start: [16,  16], goal: "684", command: "Go to room 684"}
  - {start: [16,  183], goal: "45-682", command: "Navigate to room 45-682"}
