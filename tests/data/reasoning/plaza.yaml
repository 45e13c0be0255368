format: signnav-map/1
name: "plaza"
grid: |
  ##D#D#D#D#D#D##
  #.............#
  D.............D
  #.............#
  D.............D
  #.............#
  D.............D
  #.............#
  D.............D
  #.............#
  D.............D
  #.............#
  D.............D
  #.............#
  ##D#D#D#D#D#D##
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [0, 2], room: "401"}
  - {cell: [0, 4], room: "402"}
  - {cell: [0, 6], room: "403"}
  - {cell: [0, 8], room: "404"}
  - {cell: [0, 10], room: "405"}
  - {cell: [0, 12], room: "406"}
  - {cell: [2, 0], room: "424"}
  - {cell: [2, 14], room: "407"}
  - {cell: [4, 0], room: "423"}
  - {cell: [4, 14], room: "408"}
  - {cell: [6, 0], room: "422"}
  - {cell: [6, 14], room: "409"}
  - {cell: [8, 0], room: "421"}
  - {cell: [8, 14], room: "410"}
  - {cell: [10, 0], room: "420"}
  - {cell: [10, 14], room: "411"}
  - {cell: [12, 0], room: "419"}
  - {cell: [12, 14], room: "412"}
  - {cell: [14, 2], room: "418"}
  - {cell: [14, 4], room: "417"}
  - {cell: [14, 6], room: "416"}
  - {cell: [14, 8], room: "415"}
  - {cell: [14, 10], room: "414"}
  - {cell: [14, 12], room: "413"}
meta:
  note: "Open plaza with doors on all four sides, numbered clockwise from the top-left."
  cases:
    - {"id": "a", "at": [2, 3], "goal": "405", "view": 5, "answer": "right", "category": "pattern", "note": "sees 401, 402 on the top wall"}
    - {"id": "b", "at": [12, 11], "goal": "420", "view": 5, "answer": "left", "category": "pattern", "note": "bottom wall numbers rise leftward"}
    - {"id": "c", "at": [7, 7], "goal": "410", "view": 5, "answer": "right", "category": "ambiguous", "note": "nothing in view from the middle"}
    - {"id": "d", "at": [6, 12], "goal": "412", "view": 5, "answer": "down", "category": "pattern", "note": "right wall numbers rise downward"}
    - {"id": "e", "at": [6, 2], "goal": "419", "view": 5, "answer": "down", "category": "pattern", "note": "left wall numbers rise upward, 419 is below"}
