format: signnav-map/1
name: "hallways-junction"
grid: |
  ###############################
  ##############...##############
  #############D...D#############
  ##############...##############
  #############D...D#############
  ###D##D##D##D#...#D##D##D##D###
  #.............................#
  #.............................#
  #.............................#
  ###D##D##D##D#####D##D##D##D###
  ###############################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 13], room: "317"}
  - {cell: [2, 17], room: "318"}
  - {cell: [4, 13], room: "319"}
  - {cell: [4, 17], room: "320"}
  - {cell: [5, 3], room: "301"}
  - {cell: [5, 6], room: "303"}
  - {cell: [5, 9], room: "305"}
  - {cell: [5, 12], room: "307"}
  - {cell: [5, 18], room: "309"}
  - {cell: [5, 21], room: "311"}
  - {cell: [5, 24], room: "313"}
  - {cell: [5, 27], room: "315"}
  - {cell: [9, 3], room: "302"}
  - {cell: [9, 6], room: "304"}
  - {cell: [9, 9], room: "306"}
  - {cell: [9, 12], room: "308"}
  - {cell: [9, 15], sign: "<- 301-308 | 309-316 -> | ↑ 317-320"}
  - {cell: [9, 18], room: "310"}
  - {cell: [9, 21], room: "312"}
  - {cell: [9, 24], room: "314"}
  - {cell: [9, 27], room: "316"}
meta:
  note: "Main corridor with a branch going up; a sign at the junction; odd top, even bottom."
  cases:
    - {"id": "a", "at": [7, 15], "goal": "304", "view": 5, "answer": "left", "category": "sign"}
    - {"id": "b", "at": [7, 15], "goal": "313", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "c", "at": [7, 15], "goal": "319", "view": 5, "answer": "up", "category": "sign"}
    - {"id": "d", "at": [7, 4], "goal": "315", "view": 5, "answer": "right", "category": "pattern"}
    - {"id": "e", "at": [7, 26], "goal": "303", "view": 5, "answer": "left", "category": "pattern"}
    - {"id": "f", "at": [3, 15], "goal": "305", "view": 5, "answer": "down", "category": "ambiguous", "note": "branch numbers rise downward toward 317+; the main corridor is the only way on"}
