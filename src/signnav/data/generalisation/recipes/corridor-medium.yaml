format: signnav-recipe/1
name: corridor-medium
title: Corridor Medium
group: large
size: [50, 160]
seed: 2002
layout:
  kind: corridor
  params: {row: 23, width: 3}
rooms: {depth: 20, min_depth: 8, width: [5, 8]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 1}
signs: {density: 1.0, style: "short"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
