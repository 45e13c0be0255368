format: signnav-episodes/1
map: "four-u"
episodes:
  - {start: [105,  65], goal: "3069", command: "Go to room 3069"}
  - {start: [105,  19], goal: "3009", command: "Go to room 3009"}
  - {start: [105,  61], goal: "3071", command: "Find room 3071"}
  - {start: [105,  65], goal: "3003", command: "Go to room 3003"}
  - {start: [105,  109], goal: "3018", command: "Find room 3018"}
