format: signnav-recipe/1
name: ring-sequential
title: Ring Sequential
group: large
size: [90, 150]
seed: 1003
layout:
  kind: office
  params: {ring: [13, 73, 13, 133], width: 3, cross: false}
rooms: {depth: 10, min_depth: 5, width: [6, 9]}
numbering:
  - {wings: ["ring"], scheme: "sequential", start: 1}
signs: {density: 0.9, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
