format: signnav-episodes/1
map: "wings-two"
episodes:
  - {start: [158,  79], goal: "B-218", command: "Take me to room B-218"}
  - {start: [1,  79], goal: "8", command: "Navigate to room 8"}
  - {start: [110,  81], goal: "B-118", command: "Navigate to room B-118"}
  - {start: [158,  79], goal: "B-207", command: "Go to room B-207"}
  - {start: [111,  79], goal: "B-20", command: "Go to room B-20"}
