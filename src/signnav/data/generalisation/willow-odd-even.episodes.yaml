format: signnav-episodes/1
map: "willow-odd-even"
episodes:
  - {start: [121,  75], goal: "143", command: "Navigate to room 143"}
  - {start: [59,  20], goal: "124", command: "Take me to room 124"}
  - {start: [87,  78], goal: "136", command: "Go to room 136"}
  - {start: [121,  75], goal: "142", command: "Take me to room 142"}
  - {start: [41,  125], goal: "108", command: "Navigate to room 108"}
