format: signnav-recipe/1
name: four-h
title: Four-digit H
group: large
size: [132, 150]
seed: 6001
layout:
  kind: h
  params: {west: 24, east: 122, bar: 62, width: 4, lobby_half: [2, 4]}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west"], scheme: "odd-even", start: 6001}
  - {wings: ["bar"], scheme: "odd-even", start: 6061}
  - {wings: ["east"], scheme: "odd-even", start: 6101}
signs: {density: 0.8, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
