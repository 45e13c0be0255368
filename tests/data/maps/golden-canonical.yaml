format: signnav-map/1
name: "Golden T junction"
grid: |
  ###########
  #.........#
  ####D#D####
  ####.#.####
  ###########
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [1, 1], sign: "Rooms 101-103 ->"}
  - {cell: [2, 4], room: "101"}
  - {cell: [2, 6], room: "45-103"}
  - {cell: [3, 6], room: "103", sign: "Office 103"}
defaults: {view: 3, horizon: 50, start: [1, 1]}
meta: {"frame": {"origin": [0.0, 0.0, 0.0], "resolution": 0.5}}
