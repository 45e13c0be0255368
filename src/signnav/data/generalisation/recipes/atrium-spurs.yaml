format: signnav-recipe/1
name: atrium-spurs
title: Atrium Spurs
group: large
size: [150, 150]
seed: 4002
layout:
  kind: courtyard
  params: {ring: [40, 106, 40, 106], width: 4, spurs: ["N", "S", "E", "W"]}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
  - {wings: ["spur-n"], scheme: "odd-even", start: 201}
  - {wings: ["spur-s"], scheme: "odd-even", start: 301}
  - {wings: ["spur-e"], scheme: "odd-even", start: 401}
  - {wings: ["spur-w"], scheme: "odd-even", start: 501}
signs: {density: 0.9, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
