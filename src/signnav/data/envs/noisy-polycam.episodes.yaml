format: signnav-episodes/1
map: "noisy-polycam"
episodes:
  - {start: [246,  68], goal: "705", command: "Navigate to room 705"}
  - {start: [62,  135], goal: "45-800C", command: "Navigate to room 45-800C"}
  - {start: [133,  108], goal: "45-720", command: "Find room 45-720"}
  - {start: [246,  68], goal: "45-642", command: "Go to room 45-642"}
  - {start: [202,  68], goal: "45-800K", command: "Find room 45-800K"}
  - {start: [130,  34], goal: "905", command: "Take me to room 905"}
  - {start: [246,  68], goal: "45-800B", command: "Take me to room 45-800B"}
  - {start: [62,  135], goal: "605", command: "Go to room 605"}
  - {start: [116,  69], goal: "45-722", command: "Go to room 45-722"}
  - {start: [246,  68], goal: "45-617", command: "Navigate to room 45-617"}
