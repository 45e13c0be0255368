format: signnav-multifloor/1
name: mf-block-t
title: T-Comb in blocks, three floors, lift and stairs
size: [80, 110]
seed: 24005
floors: {count: 3}
layout:
  kind: t
  params: {main: 53, branches: [20, 50], width: 4}
rooms: {depth: 10, min_depth: 5, width: [5, 8]}
numbering: {scheme: block-hundreds, building: "1"}
cores: {lift: {cost: 5}, stairs: {cost: 12, at: [6]}}
signs: {density: 0.7, unsigned: 0.34}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 5}
