format: signnav-recipe/1
name: atrium-wide
title: Atrium Wide
group: large
size: [110, 220]
seed: 4003
layout:
  kind: courtyard
  params: {ring: [22, 84, 40, 176], width: 4, spurs: ["W", "E"]}
rooms: {depth: 14, min_depth: 6, width: [7, 11]}
numbering:
  - {wings: ["ring"], scheme: "sequential", start: 1}
  - {wings: ["spur-w", "spur-e"], scheme: "odd-even", start: 101}
signs: {density: 0.9, style: "short"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
