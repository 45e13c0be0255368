format: signnav-map/1
name: "no-labels"
grid: |
  #########################D####
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  #............................#
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  ####################.........#
  ##############################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [0, 25], room: "1101"}
meta:
  note: "An empty corridor system with no labels at all; a big unexplored wing to the right."
  cases:
    - {"id": "a", "at": [7, 3], "goal": "1101", "view": 5, "answer": "right", "category": "ambiguous", "note": "only geometry: the corridor runs right"}
    - {"id": "b", "at": [7, 15], "goal": "1101", "view": 5, "answer": "right", "category": "ambiguous"}
    - {"id": "c", "at": [7, 22], "goal": "1101", "view": 5, "answer": "up", "category": "ambiguous"}
