format: signnav-episodes/1
map: "plan-office"
episodes:
  - {start: [71,  103], goal: "215", command: "Go to room 215"}
  - {start: [71,  103], goal: "234", command: "Go to room 234"}
  - {start: [83,  69], goal: "249", command: "Go to room 249"}
  - {start: [71,  103], goal: "243", command: "Navigate to room 243"}
  - {start: [21,  204], goal: "255", command: "Take me to room 255"}
