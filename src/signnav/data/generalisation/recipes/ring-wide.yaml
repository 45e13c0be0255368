format: signnav-recipe/1
name: ring-wide
title: Ring Wide
group: large
size: [110, 200]
seed: 1002
layout:
  kind: office
  params: {ring: [14, 92, 14, 182], width: 4, cross: false, direction: "ccw"}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 201}
signs: {density: 0.8, style: "short"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
