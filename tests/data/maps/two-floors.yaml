format: signnav-map/1
name: "two floors"
legend: {"#": wall, ".": free, "D": door}
levels:
  - floor: 1
    name: "Ground floor"
    grid: |
      #########
      #.......#
      #.......#
      ###D#D###
    labels:
      - {cell: [3, 3], room: "101"}
      - {cell: [3, 5], room: "102"}
      - {cell: [1, 1], sign: "Rooms 201-202 upstairs"}
  - floor: 2
    grid: |
      #########
      #.......#
      #.......#
      ###D#D###
    labels:
      - {cell: [3, 3], room: "201"}
      - {cell: [3, 5], room: "202"}
links:
  - {kind: stairs, cost: 6, cells: [[1, 1, 7], [2, 1, 7]]}
  - {kind: lift, cost: 3, cells: [[1, 2, 1], [2, 2, 1]]}
defaults: {view: 5, horizon: 200, start: [1, 4], floor: 1}
