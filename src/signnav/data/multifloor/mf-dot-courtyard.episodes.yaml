format: signnav-episodes/1
map: "mf-dot-courtyard"
episodes:
  - {start: [34,  39], goal: "3.29", command: "Take me to room 3.29", floor: 1}
  - {start: [53,  63], goal: "2.61", command: "Take me to room 2.61", floor: 2}
  - {start: [54,  29], goal: "2.33", command: "Take me to room 2.33", floor: 3}
  - {start: [34,  39], goal: "1.11", command: "Go to room 1.11", floor: 1}
  - {start: [53,  39], goal: "2.37", command: "Navigate to room 2.37", floor: 3}
  - {start: [14,  50], goal: "2.25", command: "Go to room 2.25", floor: 3}
