format: signnav-recipe/1
name: shape-h
title: H Shape
group: large
size: [120, 140]
seed: 5004
layout:
  kind: h
  params: {west: 24, east: 112, bar: 58, width: 4}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west", "bar", "east"], scheme: "odd-even", start: 101}
signs: {density: 0.9, style: "short"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
