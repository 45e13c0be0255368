format: signnav-episodes/1
map: "plan-office"
episodes:
  - {start: [71,  103], goal: "216", command: "Go to room 216"}
  - {start: [71,  103], goal: "235", command: "Go to room 235"}
  - {start: [83,  91], goal: "251", command: "Go to room 251"}
  - {start: [71,  103], goal: "245", command: "Navigate to room 245"}
  - {start: [24,  103], goal: "241", command: "Take me to room 241"}
