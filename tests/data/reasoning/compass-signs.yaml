format: signnav-map/1
name: "compass-signs"
grid: |
  #####################
  #########...#########
  ########D...#########
  #########...#########
  ########D...#########
  #########...#########
  ########D...#########
  #########...#########
  #########...####D#D##
  #...................#
  #...................#
  #...................#
  ##D#D#D##...#D#D#D###
  ########D...#########
  #########...#########
  ########D...#########
  #########...#########
  ########D...#########
  #########...#########
  #########...#########
  #####################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [2, 8], room: "901"}
  - {cell: [4, 8], room: "902"}
  - {cell: [6, 8], room: "903"}
  - {cell: [8, 8], sign: "North: 901-910. South: 911-920"}
  - {cell: [8, 12], sign: "Labs 941 through 950 to the east"}
  - {cell: [8, 16], room: "941"}
  - {cell: [8, 18], room: "943"}
  - {cell: [12, 2], room: "931"}
  - {cell: [12, 4], room: "932"}
  - {cell: [12, 6], room: "933"}
  - {cell: [12, 12], sign: "911–920 ⬇ ; 921-930 ➡ ; 931-940 ⬅"}
  - {cell: [12, 13], room: "921"}
  - {cell: [12, 15], room: "922"}
  - {cell: [12, 17], room: "923"}
  - {cell: [13, 8], room: "911"}
  - {cell: [15, 8], room: "912"}
  - {cell: [17, 8], room: "913"}
meta:
  note: "A crossroads with signs in compass words and arrows."
  cases:
    - {"id": "a", "at": [10, 10], "goal": "905", "view": 5, "answer": "up", "category": "sign"}
    - {"id": "b", "at": [10, 10], "goal": "918", "view": 5, "answer": "down", "category": "sign"}
    - {"id": "c", "at": [10, 10], "goal": "925", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "d", "at": [10, 10], "goal": "938", "view": 5, "answer": "left", "category": "sign"}
    - {"id": "e", "at": [10, 10], "goal": "947", "view": 5, "answer": "right", "category": "sign"}
    - {"id": "f", "at": [10, 10], "goal": "955", "view": 5, "answer": "up", "category": "ambiguous", "note": "no sign names 955"}
