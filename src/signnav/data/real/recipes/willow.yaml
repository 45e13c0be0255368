format: signnav-annotate/1
name: willow
title: Willow Garage (SLAM map)
plan: plans/willow-2010-02-18-0.10.yaml
seed: 22001
episodes: 10
