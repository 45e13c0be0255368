format: signnav-multifloor/1
name: mf-dot-courtyard
title: Atrium, three floors, lift and stairs
size: [70, 80]
seed: 24009
floors: {count: 3}
layout:
  kind: courtyard
  params: {ring: [14, 52, 14, 62], width: 3, spurs: ["S"]}
rooms: {depth: 10, min_depth: 5, width: [4, 7]}
numbering: {scheme: floor-dot}
cores: {lift: {cost: 5}, stairs: {cost: 12, at: [4]}}
signs: {density: 0.8, unsigned: 0.34, floor_word: Level}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 9}
