format: signnav-episodes/1
map: "willow-odd-even"
episodes:
  - {start: [121,  75], goal: "148", command: "Navigate to room 148"}
  - {start: [76,  30], goal: "133", command: "Take me to room 133"}
  - {start: [93,  55], goal: "137", command: "Go to room 137"}
  - {start: [121,  75], goal: "146", command: "Take me to room 146"}
  - {start: [52,  42], goal: "108", command: "Navigate to room 108"}
