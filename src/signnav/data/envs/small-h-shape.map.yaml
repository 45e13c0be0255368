format: signnav-map/1
name: "small-h-shape"
grid: |
  #######
  D.D#D.D
  #.###.#
  D.###.D
  #.#D#.#
  #.....D
  D.#D#.#
  #.D#D.D
  D.###.#
  #.###.D
  #######
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [1, 0], room: "2"}
  - {cell: [1, 2], room: "1"}
  - {cell: [1, 4], room: "10"}
  - {cell: [1, 6], room: "9"}
  - {cell: [3, 0], room: "3"}
  - {cell: [3, 6], room: "11"}
  - {cell: [4, 3], room: "7"}
  - {cell: [5, 1], sign: "Rooms 1-3 up. Rooms 4-6 down. Rooms 7-15 right.", facing: left}
  - {cell: [5, 3], sign: "Rooms 1-6 left. Rooms 9-15 right.", facing: left}
  - {cell: [5, 5], sign: "Rooms 1-8 left. Rooms 9-11 up. Rooms 13-15 down.", facing: right}
  - {cell: [5, 6], room: "12"}
  - {cell: [6, 0], room: "4"}
  - {cell: [6, 3], room: "8"}
  - {cell: [7, 2], room: "5"}
  - {cell: [7, 4], room: "14"}
  - {cell: [7, 6], room: "13"}
  - {cell: [8, 0], room: "6"}
  - {cell: [9, 6], room: "15"}
defaults: {view: 3, horizon: 200, start: [5, 3]}
meta: {"generator": {"recipe": "small-h-shape", "seed": 1101, "version": 1}, "group": "small", "landmarks": {"elevators": [5, 3]}, "title": "Small H-Shape"}
