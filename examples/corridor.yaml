format: signnav-map/1
name: Small corridor            # required
grid: |                         # required: one character a cell, rows top to bottom
  #########
  #.......#
  ##D#D####
legend: {"#": wall, ".": free, "D": door}   # optional; these are the defaults
labels:                         # optional; cell: [row, col], zero-based
  - {cell: [2, 2], room: "101"}
  - {cell: [2, 4], room: "103"}
  - {cell: [1, 1], sign: "Rooms 101-103 to the right"}
defaults: {view: 3, horizon: 200, start: [1, 1]}   # optional
meta: {}                        # optional, free-form, kept on save
