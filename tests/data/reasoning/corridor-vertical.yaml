format: signnav-map/1
name: "corridor-vertical"
grid: |
  #######
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #D...D#
  ##...##
  ##...##
  #######
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 1], room: "201"}
  - {cell: [2, 5], room: "202"}
  - {cell: [5, 1], room: "203"}
  - {cell: [5, 5], room: "204"}
  - {cell: [8, 1], room: "205"}
  - {cell: [8, 5], room: "206"}
  - {cell: [11, 1], room: "207"}
  - {cell: [11, 5], room: "208"}
  - {cell: [14, 1], room: "209"}
  - {cell: [14, 5], room: "210"}
  - {cell: [17, 1], room: "211"}
  - {cell: [17, 5], room: "212"}
  - {cell: [20, 1], room: "213"}
  - {cell: [20, 5], room: "214"}
  - {cell: [23, 1], room: "215"}
  - {cell: [23, 5], room: "216"}
  - {cell: [26, 1], room: "217"}
  - {cell: [26, 5], room: "218"}
meta:
  note: "Vertical corridor; odd numbers on the left wall, even on the right, increasing downward."
  cases:
    - {"id": "a", "at": [4, 3], "goal": "215", "view": 5, "answer": "down", "category": "pattern"}
    - {"id": "b", "at": [25, 3], "goal": "203", "view": 5, "answer": "up", "category": "pattern"}
    - {"id": "c", "at": [13, 3], "goal": "201", "view": 5, "answer": "up", "category": "pattern"}
    - {"id": "d", "at": [13, 3], "goal": "218", "view": 5, "answer": "down", "category": "pattern"}
    - {"id": "e", "at": [7, 2], "goal": "214", "view": 5, "answer": "down", "category": "pattern"}
