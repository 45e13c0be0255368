format: signnav-recipe/1
name: corridor-long
title: Corridor Long
group: large
size: [40, 240]
seed: 2001
layout:
  kind: corridor
  params: {row: 18, width: 4}
rooms: {depth: 15, min_depth: 8, width: [6, 9]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 101}
signs: {density: 1.0, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
