format: signnav-recipe/1
name: wings-tee
title: Wings Tee
group: large
size: [120, 220]
seed: 3003
layout:
  kind: t
  params: {main: 108, branches: [40], width: 4, lobby_half: [3, 5]}
rooms: {depth: 14, min_depth: 6, width: [7, 11]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 101, prefix: "2-"}
  - {wings: ["branch1-west"], scheme: "odd-even", start: 201, prefix: "2-"}
  - {wings: ["branch1-east"], scheme: "odd-even", start: 301, prefix: "2-"}
signs: {density: 0.9, style: "prefix"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
