# The paper's robot (section 5): a Pioneer with a SICK LMS laser (180 degrees, one beam per
# degree, 8 m used range, about 1 cm range noise) and a Sony EVI-30 camera for landmarks.
robot:
  safety_margin_m: 0.05      # C_r- keeps the radius (0.25 m) plus this from walls
laser:
  num_beams: 181
  field_of_view_deg: 180
  range_max: 8.0
  range_min: 0.02
  range_noise_sigma_m: 0.01
  dropout_probability: 0.0
  grid_cell_m: 0.0           # ray-cast grid cell; 0 picks one from the world's size
# Wheel odometry: Thrun, Burgard and Fox 2005, table 5.6 (second printing), per motion
# command: var(rot) = alpha1 rot^2 + alpha2 trans^2, var(trans) = alpha3 trans^2 +
# alpha4 (rot1^2 + rot2^2); the alphas are variances (rad^2/rad^2, rad^2/m^2, m^2/m^2,
# m^2/rad^2), as in ROS amcl's corrected "diff" model. Values for a Pioneer-class robot:
# alpha1 and alpha3 take the proportional odometry errors Player/Stage's position model
# defaults to (odom_error [0.03 0.03 0.00 0.05]: 3 % of the distance, 5 % of the rotation;
# Stage 3.1 manual, "Position model") as one standard deviation. alpha2 (1.8 degrees of
# heading per metre) and alpha4 (1 cm per radian turned) are assumptions: Stage has no such
# cross terms. The earlier values (0.02, 0.01, 0.02, 0.01: 14 % of the distance and 5.7
# degrees per metre) were 8 to 100 times these variances; --odometry-noise-scale scales them.
odometry:
  alpha1: 0.0025             # rotation noise from rotation: sd 5 % of the turn
  alpha2: 0.001              # rotation noise from translation: sd 0.032 rad per metre
  alpha3: 0.001              # translation noise from translation: sd 3.2 % of the distance
  alpha4: 0.0001             # translation noise from rotation: sd 1 cm per radian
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
  depth_step_m: 0.05         # a FREE edge across a larger range step turns at the nearer range
  min_obstacle_width_m: 0.1  # free space trusted to 0.1 m / beam spacing (5.7 m at 1 degree)
