format: signnav-floorplan/1
name: two rooms
factor: 4
labels:
  - {pixel: [17, 24], room: "101"}
  - {cell: [4, 6], room: "102"}
  - {cell: [5, 4], sign: "Room 101 to the left; Room 102 to the right."}
doors:
  - {pixel: [17, 24]}
  - {cell: [4, 6]}
  - {cell: [2, 4]}
defaults: {view: 3, horizon: 100, start: [5, 4]}
