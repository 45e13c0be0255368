format: signnav-episodes/1
map: "four-corridor"
episodes:
  - {start: [23,  110], goal: "2148", command: "Take me to room 2148"}
  - {start: [23,  218], goal: "2122", command: "Take me to room 2122"}
  - {start: [25,  198], goal: "2136", command: "Go to room 2136"}
  - {start: [23,  110], goal: "2114", command: "Find room 2114"}
  - {start: [23,  1], goal: "2129", command: "Find room 2129"}
