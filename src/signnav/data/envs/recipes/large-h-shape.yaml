format: signnav-recipe/1
name: large-h-shape
title: Large H-Shape
group: large
size: [132, 122]
seed: 13212
layout:
  kind: h
  params: {west: 14, east: 104, bar: 64, width: 4, lobby_half: [3, 6]}
rooms: {depth: 12, min_depth: 6, width: [6, 9]}
numbering:
  - {wings: [west], scheme: odd-even, start: 101}
  - {wings: [bar], scheme: odd-even, start: 201}
  - {wings: [east], scheme: odd-even, start: 301}
signs: {density: 1.0, style: words}
defaults: {view: 31, horizon: 2000}
episodes: {count: 10, seed: 21, min_fraction: 0.25}
