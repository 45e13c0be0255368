format: signnav-recipe/1
name: wings-three
title: Wings Three
group: large
size: [200, 120]
seed: 3001
layout:
  kind: t
  params: {main: 58, branches: [40, 100, 160], width: 4, lobby_half: [3, 4]}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 601, prefix: "45-"}
  - {wings: ["branch1-west", "branch1-east"], scheme: "odd-even", start: 701, prefix: "45-"}
  - {wings: ["branch2-west", "branch2-east"], scheme: "odd-even", start: 801, prefix: "45-"}
  - {wings: ["branch3-west", "branch3-east"], scheme: "odd-even", start: 901, prefix: "45-"}
signs: {density: 0.8, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
