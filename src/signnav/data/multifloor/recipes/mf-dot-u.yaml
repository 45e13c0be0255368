format: signnav-multifloor/1
name: mf-dot-u
title: U-Shape, five floors from the ground floor 0, lift only
size: [80, 100]
seed: 24012
floors: {count: 5, first: 0}
layout:
  kind: u
  params: {west: 14, east: 82, bar: 62, width: 4}
rooms: {depth: 11, min_depth: 5, width: [5, 8]}
numbering: {scheme: floor-dot, order: sequential}
cores: {lift: {cost: 4}}
signs: {density: 0.7, unsigned: 0.4, style: compass}
defaults: {view: 15, horizon: 6000}
episodes: {count: 6, seed: 12}
