format: signnav-map/1
name: "h-shape-signs"
grid: |
  #####################
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##.................##
  ##.................##
  ##.................##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #D..#############..D#
  ##..#############..##
  #####################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 1], room: "101"}
  - {cell: [2, 19], room: "109"}
  - {cell: [4, 1], room: "102"}
  - {cell: [4, 19], room: "110"}
  - {cell: [6, 1], room: "103"}
  - {cell: [6, 19], room: "111"}
  - {cell: [8, 1], room: "104"}
  - {cell: [8, 4], sign: "↑ 101-104; ↓ 105-108"}
  - {cell: [8, 10], sign: "Rooms 101–108 ←  |  Rooms 109–116 →"}
  - {cell: [8, 16], sign: "109-112 upwards. 113-116 downwards."}
  - {cell: [8, 19], room: "112"}
  - {cell: [12, 1], room: "105"}
  - {cell: [12, 19], room: "113"}
  - {cell: [14, 1], room: "106"}
  - {cell: [14, 19], room: "114"}
  - {cell: [16, 1], room: "107"}
  - {cell: [16, 19], room: "115"}
  - {cell: [18, 1], room: "108"}
  - {cell: [18, 19], room: "116"}
meta:
  note: "H-shaped floor: two legs joined by a crossbar, with signs at the crossbar and at each leg."
  cases:
    - {"id": "a", "at": [10, 10], "goal": "103", "view": 5, "answer": "left", "category": "sign"}
    - {"id": "b", "at": [10, 10], "goal": "114", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "c", "at": [10, 5], "goal": "102", "view": 5, "answer": "up", "category": "sign"}
    - {"id": "d", "at": [10, 5], "goal": "107", "view": 5, "answer": "down", "category": "sign"}
    - {"id": "e", "at": [10, 15], "goal": "110", "view": 5, "answer": "up", "category": "sign"}
    - {"id": "f", "at": [10, 15], "goal": "116", "view": 5, "answer": "down", "category": "sign"}
    - {"id": "g", "at": [10, 10], "goal": "go to room 109 please", "view": 5, "answer": "right", "category": "sign"}
