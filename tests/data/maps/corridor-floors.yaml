format: signnav-map/1
name: "corridor floors"
legend: {"#": wall, ".": free, "D": door}
levels:
  - floor: 1
    grid: |
      ###########################################
      ###D###D###D###D###D###D###D###D###D###D###
      #.........................................#
      ###########################################
    labels:
      - {cell: [1, 3], room: "101"}
      - {cell: [1, 7], room: "102"}
      - {cell: [1, 11], room: "103"}
      - {cell: [1, 15], room: "104"}
      - {cell: [1, 19], room: "105"}
      - {cell: [1, 23], room: "106"}
      - {cell: [1, 27], room: "107"}
      - {cell: [1, 31], room: "108"}
      - {cell: [1, 35], room: "109"}
      - {cell: [1, 39], room: "110"}
  - floor: 2
    grid: |
      ###########################################
      ###D###D###D###D###D###D###D###D###D###D###
      #.........................................#
      ###########################################
    labels:
      - {cell: [1, 3], room: "201"}
      - {cell: [1, 7], room: "202"}
      - {cell: [1, 11], room: "203"}
      - {cell: [1, 15], room: "204"}
      - {cell: [1, 19], room: "205"}
      - {cell: [1, 23], room: "206"}
      - {cell: [1, 27], room: "207"}
      - {cell: [1, 31], room: "208"}
      - {cell: [1, 35], room: "209"}
      - {cell: [1, 39], room: "210"}
links:
  - {kind: stairs, cost: 8, cells: [[1, 2, 1], [2, 2, 1]]}
  - {kind: stairs, cost: 8, cells: [[1, 2, 41], [2, 2, 41]]}
defaults: {view: 5, horizon: 400, start: [2, 21], floor: 1}
