format: signnav-recipe/1
name: wings-two
title: Wings Two
group: large
size: [160, 160]
seed: 3004
layout:
  kind: t
  params: {main: 78, branches: [50, 110], width: 4}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "sequential", start: 1, prefix: "B-"}
  - {wings: ["branch1-west", "branch1-east"], scheme: "odd-even", start: 101, prefix: "B-"}
  - {wings: ["branch2-west", "branch2-east"], scheme: "odd-even", start: 201, prefix: "B-"}
signs: {density: 0.8, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
