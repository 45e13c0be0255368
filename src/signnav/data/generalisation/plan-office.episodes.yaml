format: signnav-episodes/1
map: "plan-office"
episodes:
  - {start: [72,  77], goal: "213", command: "Go to room 213"}
  - {start: [72,  77], goal: "233", command: "Go to room 233"}
  - {start: [83,  167], goal: "251", command: "Go to room 251"}
  - {start: [72,  77], goal: "244", command: "Navigate to room 244"}
  - {start: [22,  22], goal: "230", command: "Take me to room 230"}
