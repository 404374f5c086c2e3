# The paper's figure 16 set-up: a 360-degree sensor with a practically unlimited range (30 m,
# beyond every room of the shipped worlds), one beam per degree.
laser:
  num_beams: 360
  field_of_view_deg: 360
  range_max: 30.0
  range_min: 0.02
  range_noise_sigma_m: 0.01
odometry:                    # as default.yaml (sources there)
  alpha1: 0.0025
  alpha2: 0.001
  alpha3: 0.001
  alpha4: 0.0001
camera:
  field_of_view_deg: 360
  max_range_m: 30.0
landmarks:
  classes_file: ../landmark_classes.yaml
  threshold: 0.8
local_region:
  range_limit_m: 0
  min_obstacle_width_m: 0    # the idealised sensor: free space trusted to the 30 m range
  arc_step_deg: 5
