format: signnav-map/1
name: "offices-suites"
grid: |
  ################################
  ##D##D##D##D##D##D##D##D##D##D##
  #..............................#
  #..............................#
  #..............................#
  ##D##D##D##D##D##D##D##D##D##D##
  ################################
legend: {"#": wall, ".": free, "D": door}
labels:
  - {cell: [1, 2], room: "641A"}
  - {cell: [1, 5], room: "641B"}
  - {cell: [1, 8], room: "641C"}
  - {cell: [1, 11], room: "641D"}
  - {cell: [1, 14], room: "641E"}
  - {cell: [1, 17], room: "641F"}
  - {cell: [1, 20], room: "641G"}
  - {cell: [1, 23], room: "641H"}
  - {cell: [1, 26], room: "641J"}
  - {cell: [1, 29], room: "641K"}
  - {cell: [5, 2], room: "600A"}
  - {cell: [5, 5], room: "600B"}
  - {cell: [5, 8], room: "617A"}
  - {cell: [5, 11], room: "600C"}
  - {cell: [5, 14], room: "601"}
  - {cell: [5, 17], room: "602"}
  - {cell: [5, 20], room: "603"}
  - {cell: [5, 23], room: "604"}
  - {cell: [5, 26], room: "605"}
  - {cell: [5, 29], room: "606"}
meta:
  note: "Offices: suites 641A-641K on the top wall; 600A, 600B, 617A, 600C then 601-606 on the bottom wall."
  cases:
    - {"id": "a", "at": [3, 6], "goal": "641G", "view": 5, "answer": "right", "category": "pattern"}
    - {"id": "b", "at": [3, 12], "goal": "641A", "view": 5, "answer": "left", "category": "pattern"}
    - {"id": "c", "at": [3, 18], "goal": "606", "view": 5, "answer": "right", "category": "pattern"}
    - {"id": "d", "at": [3, 24], "goal": "641C", "view": 5, "answer": "left", "category": "pattern"}
    - {"id": "e", "at": [3, 24], "goal": "600B", "view": 5, "answer": "left", "category": "pattern"}
    - {"id": "f", "at": [3, 6], "goal": "617", "view": 5, "answer": "right", "category": "ambiguous", "note": "617A sits among 600A-600C (the paper's failure case); 617 itself is not on this floor"}
