format: signnav-recipe/1
name: suites-hallways
title: Suites Hallways
group: large
size: [90, 200]
seed: 7003
layout:
  kind: ladder
  params: {rails: [20, 66], rungs: [60, 140], width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["rail1"], scheme: "odd-even", start: 501}
  - {wings: ["rail2"], scheme: "odd-even", start: 601}
  - {wings: ["rung1"], scheme: "suite", start: 680}
  - {wings: ["rung2"], scheme: "suite", start: 690}
signs: {density: 0.8, style: "unicode"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
