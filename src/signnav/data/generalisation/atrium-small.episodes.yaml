format: signnav-episodes/1
map: "atrium-small"
episodes:
  - {start: [29,  34], goal: "37", command: "Take me to room 37"}
  - {start: [45,  13], goal: "25", command: "Take me to room 25"}
  - {start: [55,  33], goal: "9", command: "Go to room 9"}
  - {start: [29,  34], goal: "27", command: "Find room 27"}
  - {start: [45,  55], goal: "3", command: "Find room 3"}
