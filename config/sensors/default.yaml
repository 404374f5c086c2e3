# The paper's robot (section 5): a Pioneer with a SICK LMS laser (180 degrees, one beam per
# degree, 8 m used range, about 1 cm range noise) and a Sony EVI-30 camera for landmarks.
laser:
  num_beams: 181
  field_of_view_deg: 180
  range_max: 8.0
  range_min: 0.02
  range_noise_sigma_m: 0.01
  dropout_probability: 0.0
  grid_cell_m: 0.0           # ray-cast grid cell; 0 picks one from the world's size
odometry:                    # Thrun et al. 2005, table 5.6 (variances)
  alpha1: 0.02               # rotation noise from rotation
  alpha2: 0.01               # rotation noise from translation
  alpha3: 0.02               # translation noise from translation
  alpha4: 0.01               # translation noise from rotation
camera:
  field_of_view_deg: 60
  max_range_m: 6.0
  min_range_m: 0.1
  focal_px: 500
  feature_noise_sigma: 0.05
  bearing_noise_sigma_deg: 0.5
  size_noise_sigma_px: 0.5
  min_size_px: 4
  occlusion_tolerance_m: 0.05
  solid_classes: [column]
landmarks:
  classes_file: ../landmark_classes.yaml
  threshold: 0.8             # p_j must exceed it (paper 3.1)
  max_mahalanobis: 0         # 0: no out-of-database gate
line_fitter:
  cluster_gap_m: 0.25
  cluster_gap_ratio: 6.0
  min_cluster_points: 4
  split_distance_m: 0.05
  min_line_points: 3
local_region:
  range_limit_m: 0           # 0: the laser's range_max
  arc_step_deg: 5
  corner_min_angle_deg: 30
