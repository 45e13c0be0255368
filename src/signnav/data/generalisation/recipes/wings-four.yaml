format: signnav-recipe/1
name: wings-four
title: Wings Four
group: large
size: [230, 140]
seed: 3002
layout:
  kind: t
  params: {main: 68, branches: [35, 85, 135, 185], width: 4}
rooms: {depth: 11, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 101, prefix: "7-"}
  - {wings: ["branch1-west", "branch1-east"], scheme: "odd-even", start: 201, prefix: "7-"}
  - {wings: ["branch2-west", "branch2-east"], scheme: "odd-even", start: 301, prefix: "7-"}
  - {wings: ["branch3-west", "branch3-east"], scheme: "odd-even", start: 401, prefix: "7-"}
  - {wings: ["branch4-west", "branch4-east"], scheme: "odd-even", start: 501, prefix: "7-"}
signs: {density: 0.8, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
