format: signnav-recipe/1
name: large-offices
title: Large Offices
group: large
size: [127, 211]
seed: 12721
layout:
  kind: office
  params: {ring: [14, 109, 14, 193], width: 4, cross: true, lobby_half: [3, 6]}
rooms: {depth: 12, min_depth: 6, width: [8, 12]}
numbering:
  - {wings: [ring], scheme: odd-even, start: 601}
  - {wings: [north], scheme: suite, start: 600, anomalies: [{index: 2, id: "617"}]}
  - {wings: [south], scheme: suite, start: 740}
  - {wings: [west], scheme: odd-even, start: 701}
  - {wings: [east], scheme: odd-even, start: 721}
signs: {density: 0.75, style: words}
defaults: {view: 31, horizon: 2000}
episodes: {count: 10, seed: 23, min_fraction: 0.25}
