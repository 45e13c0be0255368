format: signnav-map/1
name: "small-plaza"
grid: |
  #######
  ##D.D##
  ###.###
  #D#.#D#
  D.....D
  #.....#
  D.....D
  #.....#
  D.....D
  #D#.#D#
  ##D.D##
  ###.###
  #######
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [1, 2], room: "2"}
  - {cell: [1, 4], room: "1"}
  - {cell: [3, 1], room: "3"}
  - {cell: [3, 5], room: "4"}
  - {cell: [4, 0], room: "12"}
  - {cell: [4, 3], sign: "Rooms 1, 2 up. Rooms 3, 12 left. Rooms 4, 5 right. Rooms 6-11, 13, 14 down.", facing: up}
  - {cell: [4, 6], room: "5"}
  - {cell: [6, 0], room: "11"}
  - {cell: [6, 3], sign: "Rooms 1-5, 12 up. Room 6 right. Rooms 7-10, 13, 14 down. Room 11 left.", facing: up}
  - {cell: [6, 6], room: "6"}
  - {cell: [8, 0], room: "10"}
  - {cell: [8, 3], sign: "Rooms 1-6, 11, 12 up. Rooms 7, 8 right. Rooms 9, 10 left. Rooms 13, 14 down.", facing: down}
  - {cell: [8, 6], room: "7"}
  - {cell: [9, 1], room: "9"}
  - {cell: [9, 5], room: "8"}
  - {cell: [10, 2], room: "14"}
  - {cell: [10, 4], room: "13"}
defaults: {view: 3, horizon: 200, start: [6, 3]}
meta: {"generator": {"recipe": "small-plaza", "seed": 1307, "version": 1}, "group": "small", "landmarks": {"elevators": [6, 3]}, "title": "Small Plaza"}
