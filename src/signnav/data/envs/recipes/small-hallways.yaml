format: signnav-recipe/1
name: small-hallways
title: Small Hallways
group: small
size: [7, 11]
seed: 711
layout:
  kind: ladder
  params: {rails: [1, 5], rungs: [1, 5, 9], width: 1}
rooms: {depth: 0, min_depth: 0, width: [1, 2]}
numbering:
  - {wings: [rail1, rail2], scheme: odd-even, start: 101}
signs: {density: 0.7, style: words, lobby_header: ""}
defaults: {view: 3, horizon: 200}
episodes: {count: 10, seed: 12, min_fraction: 0.3}
