format: signnav-multifloor/1
name: mf-block-ladder
title: Two Hallways in blocks, five floors, lift only
size: [60, 110]
seed: 24008
floors: {count: 5}
layout:
  kind: ladder
  params: {rails: [14, 42], rungs: [25, 80], width: 4}
rooms: {depth: 10, min_depth: 5, width: [5, 8]}
numbering: {scheme: block-floor, order: sequential}
cores: {lift: {cost: 4}}
signs: {density: 0.7, unsigned: 0.4, floor_word: Level}
defaults: {view: 15, horizon: 6000}
episodes: {count: 6, seed: 8}
