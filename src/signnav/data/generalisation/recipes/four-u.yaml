format: signnav-recipe/1
name: four-u
title: Four-digit U
group: large
size: [130, 130]
seed: 6003
layout:
  kind: u
  params: {west: 18, east: 108, bar: 104, width: 4}
rooms: {depth: 14, min_depth: 6, width: [6, 9]}
numbering:
  - {wings: ["west", "bar", "east"], scheme: "odd-even", start: 3001}
signs: {density: 0.9, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
