# A change of the default world (share/worlds/default.yaml) between teach and
# repeat, as a building changes in a few weeks: half the posters taken down,
# two of the others swapped, every box moved by 0.2-0.4 m and turned, two lights
# switched off and one dimmed, the ambient light lowered from 0.45 to 0.3, and
# a box brought in beside the corridor. Format: share/worlds/README.md,
# "World changes". Indices are those of the scene file's lists.
posters:
  remove: [1, 3, 5, 7, 9, 11, 13, 15]
  swap: [[0, 2]]
boxes:
  move:
    - {index: 0, by: [0.3, -0.2], turn_deg: 25}
    - {index: 1, by: [-0.3, 0.0], turn_deg: -10}
    - {index: 2, by: [0.2, 0.2], turn_deg: 30}
    - {index: 3, by: [0.3, -0.1]}
    - {index: 4, by: [-0.4, 0.1], turn_deg: 15}
  add:
    - {center: [4.4, 4.9], size: [0.4, 0.4, 0.9], yaw_deg: 5, texture: crate, tile: 0.6}
lights:
  off: [1, 3]
  dim: [{index: 0, factor: 0.6}]
ambient: 0.3
