format: signnav-multifloor/1
name: mf-office-tower
title: Office Ring, six floors, lift only
size: [70, 90]
seed: 24003
floors: {count: 6}
layout:
  kind: office
  params: {ring: [12, 54, 12, 74], width: 3, cross: true, lobby_half: [1, 1]}
rooms: {depth: 9, min_depth: 4, width: [4, 7]}
numbering: {scheme: hundreds, order: sequential}
cores: {lift: {cost: 4}}
signs: {density: 0.6, unsigned: 0.34, style: unicode}
defaults: {view: 15, horizon: 6000}
episodes: {count: 6, seed: 3}
