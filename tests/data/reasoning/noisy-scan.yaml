format: signnav-map/1
name: "noisy-scan"
grid: |
  ##################################
  ##################################
  ###D#..#D###D###D##D###D#D#.#D#D##
  #.............#..................#
  #..........#.....................#
  #................#...............#
  #.......................#........#
  #...................#.........#..#
  ####D####.D#######D##.####D#######
  ##################################
  ##################################
  ##################################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 3], room: "701"}
  - {cell: [2, 8], room: "703"}
  - {cell: [2, 12], room: "705"}
  - {cell: [2, 16], room: "707"}
  - {cell: [2, 19], room: "709"}
  - {cell: [2, 23], room: "711"}
  - {cell: [2, 25], room: "713"}
  - {cell: [2, 29], room: "715"}
  - {cell: [2, 31], room: "717"}
  - {cell: [8, 4], room: "702"}
  - {cell: [8, 10], room: "706"}
  - {cell: [8, 18], room: "710"}
  - {cell: [8, 26], room: "714"}
meta:
  note: "Noisy scan: ragged walls and missing cells; 701-713 on the top wall, increasing right."
  cases:
    - {"id": "a", "at": [4, 5], "goal": "711", "view": 7, "answer": "right", "category": "pattern"}
    - {"id": "b", "at": [5, 28], "goal": "703", "view": 7, "answer": "left", "category": "pattern"}
    - {"id": "c", "at": [5, 12], "goal": "713", "view": 7, "answer": "right", "category": "pattern", "walked": [[5, 2], [5, 12]]}
    - {"id": "d", "at": [5, 22], "goal": "701", "view": 7, "answer": "left", "category": "pattern"}
    - {"id": "e", "at": [5, 9], "goal": "715", "view": 7, "answer": "right", "category": "pattern", "walked": [[5, 2], [5, 9]]}
