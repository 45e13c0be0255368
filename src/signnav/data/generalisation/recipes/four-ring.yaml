format: signnav-recipe/1
name: four-ring
title: Four-digit Ring
group: large
size: [120, 180]
seed: 6002
layout:
  kind: office
  params: {ring: [14, 102, 14, 162], width: 4, cross: false}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "sequential", start: 1001}
signs: {density: 0.8, style: "prefix"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
