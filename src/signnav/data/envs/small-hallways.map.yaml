format: signnav-map/1
name: "small-hallways"
grid: |
  #D##D##D###
  #.........#
  #.#D#.#D#.#
  #.###.###.#
  #.#D#.#D#.#
  #.........#
  #D#D##D##D#
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [0, 1], room: "101"}
  - {cell: [0, 4], room: "103"}
  - {cell: [0, 7], room: "105"}
  - {cell: [1, 5], sign: "Rooms 101-103 to the left; Rooms 105, 106 to the right; Rooms 108-114 downwards.", facing: up}
  - {cell: [1, 9], sign: "Rooms 101-108 to the left; Rooms 109-114 downwards.", facing: right}
  - {cell: [2, 3], room: "102"}
  - {cell: [2, 7], room: "106"}
  - {cell: [4, 3], room: "109"}
  - {cell: [4, 7], room: "113"}
  - {cell: [5, 1], sign: "Rooms 101-106 upwards; Rooms 109-114 to the right.", facing: right}
  - {cell: [5, 5], sign: "Rooms 101-106 upwards; Rooms 108-110 to the left; Rooms 112-114 to the right.", facing: right}
  - {cell: [6, 1], room: "108"}
  - {cell: [6, 3], room: "110"}
  - {cell: [6, 6], room: "112"}
  - {cell: [6, 9], room: "114"}
defaults: {view: 3, horizon: 200, start: [5, 1]}
meta: {"generator": {"recipe": "small-hallways", "seed": 711, "version": 1}, "group": "small", "landmarks": {"elevators": [5, 1]}, "title": "Small Hallways"}
