format: signnav-recipe/1
name: hallways-two
title: Two Hallways
group: large
size: [90, 200]
seed: 2003
layout:
  kind: ladder
  params: {rails: [20, 66], rungs: [40, 100, 160], width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["rail1"], scheme: "odd-even", start: 101}
  - {wings: ["rail2"], scheme: "odd-even", start: 201}
  - {wings: ["rung1", "rung2", "rung3"], scheme: "odd-even", start: 301}
signs: {density: 0.8, style: "unicode"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
