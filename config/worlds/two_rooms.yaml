# Two 4.8 m x 3.8 m rooms (inner size) joined by a 0.8 m door, for unit tests and quick demos.
# Native fleetmap world format (shared/world/yaml_world_loader.cpp):
#   walls: segments with a thickness, turned into rectangles that extend thickness/2 past
#          each end, so walls meeting at a corner close it;
#   obstacles: polygons [[x, y], ...];
#   landmarks: id, class (poster / door / column), pose [x, y, theta] (theta: the direction
#          the landmark faces), size (width, or diameter for columns), 3-element features;
#   starts: robot start poses [x, y, theta].
# Free space inside the walls: 9.8 x 3.8 - 2 wall stubs 0.2 x 1.5 - the column 0.3 x 0.3
# = 37.24 - 0.6 - 0.09 = 36.55 m^2.
name: two_rooms
bounds: [-1.0, -1.0, 11.0, 5.0]
walls:
  - {from: [0.0, 0.0], to: [10.0, 0.0], thickness: 0.2}
  - {from: [10.0, 0.0], to: [10.0, 4.0], thickness: 0.2}
  - {from: [10.0, 4.0], to: [0.0, 4.0], thickness: 0.2}
  - {from: [0.0, 4.0], to: [0.0, 0.0], thickness: 0.2}
  - {from: [5.0, 0.0], to: [5.0, 1.5], thickness: 0.2}   # door between y = 1.6 and y = 2.4
  - {from: [5.0, 2.5], to: [5.0, 4.0], thickness: 0.2}
obstacles:
  - [[7.35, 1.85], [7.65, 1.85], [7.65, 2.15], [7.35, 2.15]]   # the column below
landmarks:
  - {id: 1, class: poster, pose: [2.5, 3.9, -1.5707963], size: 0.6, features: [1.4, 0.75, 0.6]}
  - {id: 2, class: door, pose: [5.0, 2.0, 0.0], size: 0.8, features: [2.33, 0.45, 0.25]}
  - {id: 3, class: column, pose: [7.5, 2.0, 0.0], size: 0.3, features: [8.3, 0.6, 0.1]}
  - {id: 4, class: poster, pose: [8.5, 0.1, 1.5707963], size: 0.6, features: [1.45, 0.72, 0.62]}
starts:
  - [1.5, 2.0, 0.0]
  - [8.5, 3.0, 3.1415926]
