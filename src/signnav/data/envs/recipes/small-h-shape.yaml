format: signnav-recipe/1
name: small-h-shape
title: Small H-Shape
group: small
size: [11, 7]
seed: 1101
layout:
  kind: h
  params: {west: 1, east: 5, bar: 5, width: 1}
rooms: {depth: 0, min_depth: 0, width: [1, 2]}
numbering:
  - {wings: [west, bar, east], scheme: sequential, start: 1}
signs: {density: 1.0, style: short, lobby_header: ""}
defaults: {view: 3, horizon: 200}
episodes: {count: 10, seed: 11, min_fraction: 0.3}
