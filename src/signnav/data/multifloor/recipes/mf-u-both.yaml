format: signnav-multifloor/1
name: mf-u-both
title: U-Shape, two floors, lift and stairs
size: [80, 100]
seed: 24004
floors: {count: 2}
layout:
  kind: u
  params: {west: 14, east: 82, bar: 62, width: 4}
rooms: {depth: 11, min_depth: 5, width: [5, 8]}
numbering: {scheme: thousands}
cores: {lift: {cost: 6}, stairs: {cost: 12, at: [2]}}
signs: {density: 0.5, unsigned: 0.5, style: compass}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 4}
