format: signnav-recipe/1
name: four-corridor
title: Four-digit Corridor
group: large
size: [50, 220]
seed: 6004
layout:
  kind: corridor
  params: {row: 22, width: 4}
rooms: {depth: 19, min_depth: 8, width: [6, 9]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 2101}
signs: {density: 1.0, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
