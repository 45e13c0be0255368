format: signnav-multifloor/1
name: mf-block-h
title: H-Shape in blocks, four floors, lift and stairs
size: [70, 90]
seed: 24006
floors: {count: 4}
layout:
  kind: h
  params: {west: 12, east: 74, bar: 33, width: 4}
rooms: {depth: 10, min_depth: 5, width: [5, 8]}
numbering: {scheme: block-floor}
cores: {lift: {cost: 5}, stairs: {cost: 12, at: [2, 3]}}
signs: {density: 0.6, unsigned: 0.25, style: unicode}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 6}
