format: signnav-recipe/1
name: shape-u
title: U Shape
group: large
size: [140, 160]
seed: 5001
layout:
  kind: u
  params: {west: 20, east: 136, bar: 112, width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west", "bar", "east"], scheme: "odd-even", start: 101}
signs: {density: 0.9, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
