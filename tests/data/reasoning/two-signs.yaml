format: signnav-map/1
name: "two-signs"
grid: |
  #########################################
  #########################################
  ############D##D##D##D##D##D#############
  #.......................................#
  #.......................................#
  #.......................................#
  ####################...##################
  ####################...##################
  #########################################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 3], sign: "1001-1020 ->"}
  - {cell: [2, 12], room: "1005"}
  - {cell: [2, 15], room: "1006"}
  - {cell: [2, 18], room: "1007"}
  - {cell: [2, 21], room: "1008"}
  - {cell: [2, 24], room: "1009"}
  - {cell: [2, 27], room: "1010"}
  - {cell: [2, 37], sign: "<- 1001-1020"}
meta:
  note: "A long corridor with a sign at each end that both name room 1010."
  cases:
    - {"id": "a", "at": [4, 3], "goal": "1010", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "b", "at": [4, 37], "goal": "1010", "view": 5, "answer": "left", "category": "sign"}
    - {"id": "c", "at": [4, 4], "goal": "1020", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "d", "at": [4, 36], "goal": "1002", "view": 5, "answer": "left", "category": "sign"}
    - {"id": "e", "at": [6, 21], "goal": "1008", "view": 5, "answer": "up", "category": "ambiguous", "note": "a stub below the corridor; nothing in view"}
