format: signnav-annotate/1
name: willow-odd-even
title: Willow Garage (odd-even)
plan: plans/willow-2010-02-18-0.10.yaml
seed: 12001
numbering: "odd-even"
start: 101
