# Landmark class database (paper section 3.1: posters, doors and columns of known size,
# identified by Bayes rule from a feature vector). Loaded by shared/config
# (LoadLandmarkClasses) and referenced from config/sensors/*.yaml as landmarks.classes_file.
#
# Features, 3-D, as a segmentation step would measure them on the object's image region:
#   [0] aspect ratio: height / width of the object's image region
#   [1] mean brightness of the region, 0 (black) .. 1 (white)
#   [2] vertical-edge density inside the region, 0 .. 1 (text and pictures are dense)
# The values are illustrative (no learning data set ships with the project); known sizes are
# typical of an office building: a 0.6 m wide poster, a 0.9 m door, a 0.3 m column.
classes:
  - name: poster
    known_size_m: 0.6      # width
    prior: 0.4
    mean: [1.4, 0.75, 0.6]
    sigma: [0.15, 0.08, 0.08]
  - name: door
    known_size_m: 0.9      # width of the door leaf
    prior: 0.4
    mean: [2.33, 0.45, 0.25]
    sigma: [0.2, 0.1, 0.08]
  - name: column
    known_size_m: 0.3      # diameter
    prior: 0.2
    mean: [8.3, 0.6, 0.1]
    sigma: [1.0, 0.1, 0.05]
