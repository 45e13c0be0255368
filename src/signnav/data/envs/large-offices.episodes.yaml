format: signnav-episodes/1
map: "large-offices"
episodes:
  - {start: [62,  104], goal: "603", command: "Find room 603"}
  - {start: [62,  15], goal: "663", command: "Navigate to room 663"}
  - {start: [16,  62], goal: "682", command: "Go to room 682"}
  - {start: [62,  104], goal: "611", command: "Find room 611"}
  - {start: [110,  194], goal: "714", command: "Navigate to room 714"}
  - {start: [17,  115], goal: "649", command: "Go to room 649"}
  - {start: [62,  104], goal: "610", command: "Find room 610"}
  - {start: [110,  15], goal: "647", command: "Find room 647"}
  - {start: [61,  108], goal: "679", command: "Navigate to room 679"}
  - {start: [62,  104], goal: "652", command: "Go to room 652"}
