format: signnav-map/1
name: "corridor-odd-even"
grid: |
  #########################
  ##D###D###D###D###D###D##
  #.......................#
  #.......................#
  ##D###D###D###D###D###D##
  #########################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [1, 2], room: "101"}
  - {cell: [1, 6], room: "103"}
  - {cell: [1, 10], room: "105"}
  - {cell: [1, 14], room: "107"}
  - {cell: [1, 18], room: "109"}
  - {cell: [1, 22], room: "111"}
  - {cell: [4, 2], room: "102"}
  - {cell: [4, 6], room: "104"}
  - {cell: [4, 10], room: "106"}
  - {cell: [4, 14], room: "108"}
  - {cell: [4, 18], room: "110"}
  - {cell: [4, 22], room: "112"}
meta:
  note: "Straight corridor; odd numbers on the top wall, even on the bottom, increasing to the right."
  cases:
    - {"id": "a", "at": [2, 3], "goal": "109", "view": 7, "answer": "right", "category": "pattern"}
    - {"id": "b", "at": [3, 3], "goal": "112", "view": 7, "answer": "right", "category": "pattern"}
    - {"id": "c", "at": [3, 21], "goal": "103", "view": 7, "answer": "left", "category": "pattern"}
    - {"id": "d", "at": [2, 12], "goal": "111", "view": 7, "answer": "right", "category": "pattern"}
    - {"id": "e", "at": [2, 12], "goal": "102", "view": 7, "answer": "left", "category": "pattern"}
    - {"id": "f", "at": [3, 12], "goal": "Room 101", "view": 7, "answer": "left", "category": "pattern", "note": "goal given as a command"}
