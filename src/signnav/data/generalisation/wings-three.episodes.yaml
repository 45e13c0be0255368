format: signnav-episodes/1
map: "wings-three"
episodes:
  - {start: [195,  59], goal: "45-712", command: "Find room 45-712"}
  - {start: [195,  59], goal: "45-622", command: "Go to room 45-622"}
  - {start: [55,  59], goal: "45-915", command: "Navigate to room 45-915"}
  - {start: [195,  59], goal: "45-631", command: "Navigate to room 45-631"}
  - {start: [41,  59], goal: "45-602", command: "Take me to room 45-602"}
