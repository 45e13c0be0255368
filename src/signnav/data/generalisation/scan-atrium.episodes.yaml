format: signnav-episodes/1
map: "scan-atrium"
episodes:
  - {start: [75,  75], goal: "133", command: "Find room 133"}
  - {start: [108,  108], goal: "208", command: "Go to room 208"}
  - {start: [40,  92], goal: "205", command: "Take me to room 205"}
  - {start: [75,  75], goal: "113", command: "Navigate to room 113"}
  - {start: [1,  75], goal: "123", command: "Navigate to room 123"}
