format: signnav-suite/1
name: real
buildings:
  - {name: willow, family: real, split: test}
  - {name: hospital-aws, family: real, split: test}
