# One straight 11 m path along the middle of share/worlds/long_corridor.yaml.
paths:
  - name: straight
    speed: 0.2
    waypoints: [[1.5, 1.1], [12.5, 1.1]]
