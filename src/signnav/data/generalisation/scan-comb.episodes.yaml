format: signnav-episodes/1
map: "scan-comb"
episodes:
  - {start: [228,  69], goal: "407", command: "Take me to room 407"}
  - {start: [137,  138], goal: "302", command: "Take me to room 302"}
  - {start: [211,  70], goal: "510", command: "Go to room 510"}
  - {start: [228,  69], goal: "221", command: "Find room 221"}
  - {start: [37,  69], goal: "323", command: "Find room 323"}
