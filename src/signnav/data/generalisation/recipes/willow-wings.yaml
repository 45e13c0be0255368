format: signnav-annotate/1
name: willow-wings
title: Willow Garage (wings)
plan: plans/willow-2010-02-18-0.10.yaml
seed: 12002
numbering: "wings"
start: 1
prefix: "3-"
signs: {density: 1.0, style: "compound"}
