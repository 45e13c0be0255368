format: signnav-multifloor/1
name: mf-dot-office
title: Office Ring, two floors, lift and stairs
size: [70, 90]
seed: 24011
floors: {count: 2}
layout:
  kind: office
  params: {ring: [12, 54, 12, 74], width: 3, cross: true, lobby_half: [1, 1]}
rooms: {depth: 9, min_depth: 4, width: [4, 7]}
numbering: {scheme: floor-dot}
cores: {lift: {cost: 6}, stairs: {cost: 12, at: [0, 2]}}
signs: {density: 0.6, unsigned: 0.5, style: arrows, directories: false}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 11}
