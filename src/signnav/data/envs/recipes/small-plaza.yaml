format: signnav-recipe/1
name: small-plaza
title: Small Plaza
group: small
size: [13, 7]
seed: 1307
layout:
  kind: plaza
  params: {plaza: [4, 9, 1, 6], spine: 3, width: 1}
rooms: {depth: 0, min_depth: 0, width: [1, 1]}
numbering:
  - {wings: [north, plaza-n, plaza-e, plaza-s, plaza-w, south], scheme: sequential, start: 1}
signs: {density: 1.0, style: short, lobby_header: ""}
defaults: {view: 3, horizon: 200}
episodes: {count: 10, seed: 13, min_fraction: 0.3}
