format: signnav-recipe/1
name: shape-t
title: T Shape
group: large
size: [110, 200]
seed: 5003
layout:
  kind: t
  params: {main: 98, branches: [18], width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main", "branch1-west", "branch1-east"], scheme: "odd-even", start: 101}
signs: {density: 0.9, style: "prefix"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
